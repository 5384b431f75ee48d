taugait_checkpoint: 1
generation: 19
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

rng: 15541158416791181174 17554623718293599826 15195779965691531668 14661583167669171238 12182785409237245101 8526963282438226897 2072726187850283203 5477631878888438298 3125620814398376548 8679723199685626380 8597871112810909625 3662502409065360823 4578770716893491592 16110942212377579260 18346830534261295998 4556882390082493758 9985179958978397065 8376928594966803315 15471789095154487358 2101867618508582029 18089286637429005430 12848924665760702099 18422735517749886088 417466898572348525 13308510771911887011 5954441880455553437 14993306507960902457 14454706243115361455 10553153160817101753 3513292632459467501 15245326179484028188 5863364591376221029 606672475687322748 9929378510793462237 369906682379153865 11655223206072699641 3475398458569770175 14500754775582919869 13172576497843472921 11100068197574664665 15250666311362849923 894843847320140803 13669624061587170435 12349651552597800673 2707518941101433290 18247771703206438564 1566642275538374342 6987877089926247868 13344372948237299876 6503836082567193427 2937865091831048796 9130470808825968179 7758533915179230831 11871275604698247762 12199751836607124392 2433047929789744552 631286482076449012 8628270299617846515 13528029333823815577 7417565817972510119 7085851676969029050 9549537085011809058 792537799666825619 14212609099058670956 5054565901474215309 10455281472113184788 11586427222937098052 8175333425402152224 3730729056369875912 14289664814834756012 6685584956329623397 12667224147615675257 1667508652500911592 15464897236377148818 9238453576279009268 18042396720125566457 10393491546144101735 839336556630906099 1008166430730722048 12533814191771053032 2604243651253376541 11087456008746729627 2108360281098863301 6946223414671583621 4128957907931028576 12658640677299857038 17207596747446560462 2978708971668534188 15650303884313948942 8419781211542347673 2225540598612291984 17475229410484302504 9004234051718624785 9377577674099667600 3685285893260257565 137118821300164940 8114917217205308093 9894804293933292027 13475181939750916215 17516112535241497357 7615031026728971154 5650632853393251471 7873430408232621090 15273665727921703820 14273796549769395577 15459647425871384098 6366555088009862710 17274799686747274286 13520909139538750983 4946094077579221748 14807087785265006561 4177428406947128729 18023380415964148441 10856077707264387742 2724481382641711776 4515621782975034580 8045759032306298526 15220476765393856782 6328549671504281798 12670195127400635004 8004280664650165315 13818873603779045236 5602782884861716390 2921823331764323768 17242868643320400010 2721959765255133710 9636504235243513173 11804239925881768641 6174847081406295082 11804939561496746357 9905964835704501150 12219441675740712826 16485479746690701307 2444992524882210333 8693853386027733511 15377472855386295383 17726659357542497900 8098609215494462484 2287826566900127888 18040506830047472471 2149520481219348775 11071578046085480593 3944926704475987940 7580865364854278958 8415182575723229279 16008177885069520371 13811651587692030563 4844248461478759658 13780473337371573658 11736438798062400353 17423226370439759467 9131606390813535410 1585976142777176994 12656109761720341936 13299888746229173950 17308052781056619236 17697120814701197283 5657816521957097654 16998329619289011143 17662150719863260023 8227852876903143804 7324078482658359063 2887199664863864848 15723185645081979272 995880946335320735 1725126806335887961 7101687034950651239 16498834051918630866 4783088131578854555 16238466211148393326 11273231924046672956 2538323032990197442 10919938456254382677 6223404640330237988 10056775496067276176 2565221345899605726 2143243735925503201 11835944726234931979 8034068157981600034 11679185733386065704 12206428861368009021 13198141716583028537 9506029469384844912 10259022714378084198 922281201778196886 2630336180052252272 4585206499792954800 15903215549364014885 13234803304558179711 8617188401163612143 10054131026720100731 2626166316940122168 10946996868971430152 1182684904389564836 1071748902029875118 7677156588826800897 8166775355829966843 4106068752319334818 1579837274671722128 16039787854094404771 10141569360375511480 9972106522844769606 14606245505725819415 9478064374646276901 17815282903412732240 2836148736282477312 17712940781946258826 9063576792633353020 17025751762068096436 4688089979902433048 6382618509970372650 808024373774198685 1169182855053003048 7924205607512411830 14436773613916973819 5188616763899429109 6356106745735917601 8390115577913604319 5047130885629714909 2306853748607815507 631360305938786552 12138548447128312991 17827720227768607802 8952416149883738683 12638238059829026765 5480285638597926064 15689328808343048690 16618097051638852898 14502314792636280192 8735855846518541195 14275174019689630545 8037137994436486540 16513854439362482349 13635003773907434919 13199352927019978560 12027633239593319118 4454160076679592523 3447040637240753365 8752788467751251040 4916413872264688598 9444542510630947834 7436423023528117902 2968432602983384582 9168448713630983522 2268080114172932726 16397368211852592846 15500553000654961626 3505187061678653849 10159290840079503201 279799630363438126 12962775251096394313 654460768676316778 13041632578073871635 13918857358211643789 16160625954796417598 17728595250117247595 3092153295870284517 17234770378873110976 3941726209016447098 10801022780034778699 202998464363246634 14227469944024822193 3267128867517132052 3901276944452463492 4475221248408476276 8443270388103989383 7806441698468017881 10402711532272199296 13660783544389777725 2578275611906635665 9476789125863844312 8301828625554465752 17755806146178554148 6922212066827873537 2526662401098618500 18102754592413114450 12883553094696610922 1742906552979282782 2540121762352295180 5828811048114025566 7731877955356874135 9383398214494522270 4147799104831071629 18423628392885428610 8259928502838581587 13379447029412664503 10196970275920353820 15049511360986205103 16525609770061157525 2148937350735885626 13348102563370082882 6801246648079253392 17811533399073812114 1106744820696831973 7789145268693290121 10918135533917508710 16605936459473194422 5744912187061039820 652248679111232360 16909853624657078314 2975211303439171102 1622279861115448921 16395983755500788531 5562695748833576630 3616981010764052159 309555438760573965 11063357268908445711 8345505705033702651 13140349088789249310 8032443296232369180 17117301264451478953 10228504748938754399 20
next_genome_id: 2000
next_species_id: 3
threshold: 6
innovations:
  next_node: 8
  next_innovation: 12
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 6, 11]]
  splits: [[1, 6, 7]]
genomes:
  - id: 1900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7956300322613096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.260109131382168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7510006082969672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5174128767984494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5647586500535957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09735221342025308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.058922484056904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7145913627961102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9890345995253553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6796626048703281, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4005356386392767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7045266337924234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4440015558126645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0961547037191552, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.928789954712828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43909498432330873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4781497274533726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0143456747922617, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3082677640226248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6776124796998226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6008012397185196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0878696788550428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47724843164835473, enabled: true}
  - id: 1904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5121722952585168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5620778972897613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.566436686311773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0469170821237404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9475156116301209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1753009619194944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0018444947650644722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21572361437396936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0341834041780862, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.404359293937394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5214537098348363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026139766048678403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4781497274533726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8772748087596143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.108453615066266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13787932098123856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1421543532261091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9183422207290791, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7858468176464354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1043750558102543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4138405495446373, enabled: true}
  - id: 1908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.218740373383871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3405265801380474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3336939664657341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4483852879340456, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18494169460942286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.793505027773501, enabled: true}
  - id: 1909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.44437923681692915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5422263855388669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3584273554062957, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8549595265683887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9179356927296107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.362132704865647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9044055874813166, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2501552774965128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33461710082795526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8936597536930868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5219461102205445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8449103013521693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7221606451076807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23395308760974842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0878696788550428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3886710957568875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7956300322613096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7510006082969672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568247668207074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7881399718943158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5996396523529701, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.742920653148481, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7244683846429532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7801854697044066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3755136721926964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9683138680779733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5471362673485398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9235964006666182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9390049911758857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3755136721926964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7229377204017493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9954174885242366, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6193407784449487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7192428150228555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9999811941150583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6521729873615434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.12061119833797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7218425014943175, enabled: true}
  - id: 1917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1532045472908923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8332137540831097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5668113532439412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2883831630215782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1482630596749499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.693965111072274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5148397897009063, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47772493922317216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0786104807598726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.32653541395778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10685811617379659, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6298449626969262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7881399718943158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6994552584792284, enabled: true}
  - id: 1920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6597417031877432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718023639993866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5668113532439412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8655608176895067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.761809844902629, enabled: true}
  - id: 1921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.232627229136268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8189590835353038, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7178844000868527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1753009619194944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8651806867626859, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.510501437362799, enabled: true}
  - id: 1922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2051011736329812, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.063441466933898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0184735247707735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23143032129940766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9163927008171956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.571436511865877, enabled: true}
  - id: 1923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9428271459857527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4960019676608571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.532856422875132, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6756622027462944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672496039879262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8316698985756448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6911236051494596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3591858481166237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26979667806115676, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.515422086765555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6989265857895053, enabled: true}
  - id: 1925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6232031878562954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7801854697044066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9737352158510573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1547590771338658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4935775299713643, enabled: true}
  - id: 1926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6040741223087046, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4138554523191783, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05972425709161472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1732230442421798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9697947181978117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35080052074984325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1043750558102543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4781497274533726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8912777107561924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.689462570266633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8214088896728908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33291612682216154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.38296485068990904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8518113159037332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6193407784449487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7675664193440087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6955997888679849, enabled: true}
  - id: 1929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6756622027462944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9051587207827978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.108453615066266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7178844000868527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9163927008171956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8911595468007106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.065553396117755, enabled: true}
  - id: 1930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2954405544858728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4814074791730145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47386601354657615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6875369174702843, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2672646629324847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6176941728986074, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.800181184016005, enabled: true}
  - id: 1931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21572361437396936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10647654842436566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026139766048678403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.40081398447091304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718023639993866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2456496202221381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6879582387400999, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28468076555501043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0981842320882524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5350475587952248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.54978603559941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7843936793608264, enabled: true}
  - id: 1934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20513863725400072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49002254741727735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7881399718943158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8882999743331705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6310455694913127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.01966790787417183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1753009619194944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.12061119833797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4971781878536827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3989700995766572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7540675461264705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.222710098685082, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4183033736533939, enabled: true}
  - id: 1937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19629817071685127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3755136721926964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22221832724320995, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4603120353635484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9683138680779733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3489483120846935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.18032919637434514, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.578639766529866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6310455694913127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6538168452962951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8394257308119599, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.12061119833797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35080052074984325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6310455694913127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8214088896728908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21572361437396936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0920036793163672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3461046208244434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5480582779482788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026139766048678403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7284471794379037, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.34945669182487027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07033587348422532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6196944028401621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7956300322613096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8033486740713252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47386601354657615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8955373534439097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.868912632812262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5439997010380108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09735221342025308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1136237755491774, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9473493388688146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6911236051494596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6572534343413263, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09902202779556146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23395308760974842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0878696788550428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43478627425538163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718023639993866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5668113532439412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0897990859322986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
  - id: 1945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6235976698218153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6193407784449487, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06656112743224041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42215137437173156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.223760717705312, enabled: true}
  - id: 1946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3026697523616693, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2735984826194855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7801854697044066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9492238287580514, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.108453615066266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13684109556724744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4432065516044177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42215137437173156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5992877055097563, enabled: true}
  - id: 1947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.025690854415620135, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.64233707342608, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672496039879262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3090408666877319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.003165322025619449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7801854697044066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47386601354657615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14481534136561885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28153828122410723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9276697959901383, enabled: true}
  - id: 1950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09407962907500775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.097682183451247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47386601354657615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6538168452962951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28153828122410723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2183835272626141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5846164239477261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8634183787897767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6735650834024702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6804631278276647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6911236051494596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.113422134327852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24841953710538284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3591858481166237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2759923698154705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.515422086765555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21572361437396936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16576493442741047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9236750174762864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8021021704663371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24908933429983646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026139766048678403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7132300171928088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6545016919515455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4547233285135066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8750025692109902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46461152603840095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672496039879262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.03752312600679, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.515422086765555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9542640298634225, enabled: true}
  - id: 1956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6348036589457298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9235964006666182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3720034675090118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0184735247707735, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4326499339975634, enabled: true}
  - id: 1957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8246127075447226, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.046913821692373237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3624836996225813, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5414190065360713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.485361256895355, enabled: true}
  - id: 1958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35080052074984325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4621532808365334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16822440606920974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12782631866872401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8214088896728908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.079331588868066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8390127067304076, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.097682183451247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9132704484491341, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.473066948571369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9830794769651279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9113183067836492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3706814622916959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7858468176464354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672496039879262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6804631278276647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5719114823225362, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32070565704407006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.275313797127163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672496039879262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9376171527194506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3156330758844825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.515422086765555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1642566338810894, enabled: true}
  - id: 1962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19629817071685127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4781497274533726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3148497682203142, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8214088896728908, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2194950510264266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0967256124234208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9830794769651279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9158893482043342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3409110163837319, enabled: true}
  - id: 1964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3824602660365246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4781497274533726, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8772748087596143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3965624645248416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13787932098123856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13572407259746222, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0878696788550428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7640211857999323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.097682183451247, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6538168452962951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6554529350102596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5214537098348363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2762089039004363, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.656403363585667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718023639993866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.35119070531040075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5365352401922368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2839741876801616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07359709070984169, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0897990859322986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.571436511865877, enabled: true}
  - id: 1967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8317002115400618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6310455694913127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6538168452962951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08362644528744512, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16819250806402675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1043750558102543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17956739449996828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8772748087596143, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3082677640226248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0028973307815132743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.39829334011120254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6911236051494596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0620676269239069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24355961460800413, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23395308760974842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.108453615066266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13684109556724744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9163927008171956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8911595468007106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.275313797127163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0447220756210944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.007054561375147594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9830794769651279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4705120542473957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9158893482043342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1041175002715613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7539176244459904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.054418058694324284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09735221342025308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6310455694913127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7479334104263895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3082677640226248, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.09245513245045073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1788523207790071, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19629817071685127, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3755136721926964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9683138680779733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7726331080431907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5718053605106029, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026139766048678403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.006179042445039196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21572361437396936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11156698372360901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.50851849157551, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.506264967054896, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4090627108706255, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026139766048678403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5857111862720505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3838257774941748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0786104807598726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7221606451076807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41268330389601887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8549595265683887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23395308760974842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.362132704865647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4381324358696328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48199604814720565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04301605989036679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6538168452962951, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9316452274675918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9163927008171956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31735982360101633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8929953059006183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8584719229279891, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5086740351146015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9482575482227975, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6953664722027166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.378345341973683, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1043750558102543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2239991043882805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8912777107561924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9158893482043342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657075965128543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49002254741727735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7881399718943158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9063721533585052, enabled: true}
  - id: 1982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.483779902084215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5612375847843163, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5862897521226058, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7793777579978312, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49002254741727735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3860355702086889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7215136873635977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0927922022298586, enabled: true}
  - id: 1983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8194727686274209, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5191511312625973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6804631278276647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.3079784794133857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.704660392639588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6170143439992521, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6773712448807891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15321346781432377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42215137437173156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2735984826194855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2508666480639503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5365352401922368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8555627070745406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13684109556724744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.32731585696741283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8911595468007106, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.571436511865877, enabled: true}
  - id: 1985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.33291612682216154, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7242252974159026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6032190112947675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6510980319470621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9375885960790094, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3015651138127815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3591858481166237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4996781304506514, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2279661648612072, enabled: true}
  - id: 1986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7858468176464354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.457401298688958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.229732127718217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.32070565704407006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8194139489784942, enabled: true}
  - id: 1987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.712626736092122, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7801854697044066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6375733442026853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3235827540811368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10328972544880669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06656112743224041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5217706145787424, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7777427641837191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2332412845263163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1979141042090289, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7221606451076807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9934565591906355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5844671333096572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23395308760974842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01946610304560914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6989265857895053, enabled: true}
  - id: 1989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.148435153713342, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0786104807598726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.001703173072004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9830794769651279, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0547758992773038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6367075048968085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.45785147952578353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8946243431536534, enabled: true}
  - id: 1990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12982526870279587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8410102816984497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3718023639993866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08167743009768746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1977392077925288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5668113532439412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12721201354262635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9772199650483633, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4220096275863294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8686513817600372, enabled: true}
  - id: 1991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.759301741525229, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7510765359814763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0057946983007725605, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0179866809424833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1753009619194944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01946610304560914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6989265857895053, enabled: true}
  - id: 1992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.664283702898075, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.2917815187690778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47386601354657615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.2524733698304518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5874122915581566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0740190591151209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9206698292187503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35985168731810085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.721254848850314, enabled: true}
  - id: 1993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0676620676757977, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13566545878285496, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1988471112527128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.47386601354657615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8223574645235567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4544281804667056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03731794437062019, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.27327008674092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.982321509267809, enabled: true}
  - id: 1994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.380298345368168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.057141030993243, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5577786801518696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06656112743224041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9683138680779733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.672496039879262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6804631278276647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6332374485099542, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.7038698294657517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3591858481166237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15321346781432377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.515422086765555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3587488514837864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.25150629320748186, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44223222714587723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3388601960687116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7178844000868527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23395308760974842, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3224568612564764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.450371091207658, enabled: true}
  - id: 1997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9961481483702974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.047668599831675484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1545164000336463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6076639550325744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7599421877217778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35533339177766077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.021413067578829104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9589430269365273, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7177312488687394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
  - id: 1998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4265895760530791, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3602292891507917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5127458125444277, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22086358059606065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13986179451379838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8549595265683887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8578891463336804, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.362132704865647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9390056633151942, enabled: true}
  - id: 1999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6756622027462944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579082766465643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08261263532945806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4775945689060379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7178844000868527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2115990330461175, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.01946610304560914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5888959330273107, enabled: true}
species:
  - id: 0
    best_fitness: 0.27145863207889986
    last_improved: 6
    created: 0
    members: [1900, 1901, 1902, 1903, 1904, 1905, 1906, 1907, 1908, 1909, 1910, 1911, 1912, 1913, 1914, 1915, 1916, 1917, 1918, 1919, 1920, 1921, 1922, 1923, 1924, 1925, 1926, 1927, 1928, 1929, 1930, 1931, 1932, 1933, 1934, 1935, 1936, 1937, 1938, 1939, 1940, 1941, 1942, 1943, 1944, 1945, 1946, 1947, 1948, 1949, 1950, 1951, 1952, 1953, 1954, 1955, 1956, 1957, 1958, 1959, 1960, 1961, 1962, 1963, 1964, 1965, 1966, 1967, 1968, 1969, 1970, 1971, 1972, 1973, 1974, 1975, 1976, 1977, 1978, 1979, 1980, 1981, 1982, 1983, 1984, 1985, 1986, 1987, 1988, 1989, 1990, 1991, 1992, 1993, 1994, 1995, 1996, 1997, 1998, 1999]
    representative:
      id: 1825
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.724220549986701, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.14384418462311865, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.807985930366671, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9650250209621345, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.383424340914133, enabled: true}
champion:
  fitness: 0.27145863207889986
  generation: 6
  genome:
    id: 647
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
history:
  - [0, 1.8353762253647846e-195, 1.8353762253647846e-197, 0, 0, 52, 1, 6, 10, 0]
  - [1, 0.10781187490482218, 0.0010781187490482218, 0.010727146110120867, 0, 112, 1, 6, 10, 0]
  - [2, 0.11226952566826745, 0.0022008140057308964, 0.01540892226454807, 0, 215, 1, 6, 10, 0]
  - [3, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 300, 1, 6, 10, 0]
  - [4, 0.11226952566826745, 0.0011226952566826744, 0.011170676760984568, 0, 400, 1, 6, 10, 0]
  - [5, 0.11226952566826745, 0.0011227048111351588, 0.01117067580113043, 0, 500, 1, 6, 10, 0]
  - [6, 0.27145863207889986, 0.003837281577471673, 0.02912417592541369, 0, 647, 1, 6, 10, 0]
  - [7, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 700, 1, 6, 10, 0]
  - [8, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 800, 2, 6, 10, 0]
  - [9, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 900, 1, 6, 10, 0]
  - [10, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1000, 1, 6, 10, 0]
  - [11, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1100, 2, 6, 10, 0]
  - [12, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1200, 1, 6, 10, 0]
  - [13, 0.27145863207889986, 0.0027145863208038945, 0.027009792861263916, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1400, 1, 6, 10, 0]
  - [15, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1500, 1, 6, 10, 0]
  - [16, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1600, 1, 6, 10, 0]
  - [17, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1700, 1, 6, 10, 0]
  - [18, 0.27145863207889986, 0.002714586320788999, 0.027009792861265366, 0, 1800, 1, 6, 10, 0]
# checksum fnv1a64 2c0dac72b1c11f52
