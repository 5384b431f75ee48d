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

rng: 9349911971232537398 9686377595138113762 8434071724076462942 15882050067020377455 811885115943667641 6701028196342394733 8080827197749566673 10815343798709160396 4794177326536390248 960790668754576692 11139456502962241972 12723186829817420342 1220341472839136094 10420566359728194862 11323209540625401031 9002473878647273691 199469906062523703 3696145466513217387 4268839016333951931 14688050781761950167 18339954484703253844 15560282289998317730 13586095617045814256 5667677387017693925 5144923908577145530 2567780073071653847 8104823287888128301 8944647621356840333 10555114579844642119 10471718373989101263 17704055263724929851 4491233657532545448 737381646011404955 17323020527134124315 13830642654808063983 11505523362223620408 9814295177259420749 5461217915842901033 14975344778665184425 8612745314628335718 16761428818707723244 9052249903816057506 16204714751240226451 1357196434608287181 1681934917273058126 2600879209769588969 5712402567039335123 4575849016647723899 18114418931556159389 15637894490191500151 3691925162179103047 17096158978975223527 14199446548787772273 352646479885310284 3451703811742503976 5279786194648295386 3872675476805386595 11767544699819017813 6895982384761864681 14273294450930622160 3890311003516336652 7331480141550704626 8325237253959032401 14674180462772417798 15471007151628775759 12232549427699949594 17390777441583722 2826966604958442734 3201517930477238349 11762816563715470403 12903242007920326120 8919664050515188130 3558322257201660721 12681782234132963361 16298448866122894592 10240992431102533784 9184796821505560323 220198466288664115 4503578415760522323 18413052050383626536 9732813856332858203 9049924462834493368 1294861273091161239 12829335815056102884 3311112698994349356 8388153557578950177 16700819458459305571 4717297003154850086 312881342533890048 12489232097538776689 2673683360226681700 13091903619117517344 17175299783924647210 7366081873262744493 9849793306608779861 13477940734302020249 2041473324980044924 18194566815130257453 3995712994482956474 10262394548639894055 12300930415268136310 15637888052291116441 13150008909092071367 16943075687170033496 943502606648758458 4664643713575913386 17737919415419253919 4962468164349525122 14496007323631893480 11027057405478367441 1356335856750784191 17704759592887891216 3018079329190195642 15885263290164820345 18367888447923448010 7169487099391520324 6791455934738703674 162845915048190259 14327316022900635231 8655803085325527070 9862706764458542297 8889899817200009219 3332426142177299895 2929902597702415471 16394539882659386868 4745785878393533684 3596287909733868388 6623617787343330771 1982390280852358798 9423681102474706272 9017038823036062403 15686705692243160469 12807181840452993954 1107766478330016943 16630902407673125828 6003085609693932489 11571225394768734769 2132020158181095584 16449087734509586703 7357220998923370113 1788314285478263199 16769085753649428638 1261350630996262558 10195106619223721790 16265277938748495199 15471769206717569445 642784102597794418 15866612893412607432 13482475468235569624 14247075824015009182 762195911358948741 17339485682056570776 1202493688326733651 17411549409890566477 5637954670638427447 2990869530877163787 2737348800017721294 10157419728695515513 11641817830356202958 1531007616463335650 16389320777040989763 15235623285386956057 6945933390147142336 17356149990972614149 16697188464137868699 6525643567392184294 1919256674604074017 15529720715389696928 6812024718938229905 6888876213012078459 7031758428967152690 6322464094257845135 12587267847323449797 9555029089715828866 591912851459194003 16281624409799745854 10999438862428143451 9499556195450250819 349262471904449143 16488806541088667346 3094222683623458471 4625749336202058464 12041459449083148164 2062914389494627981 14149341139585949185 12738637529879883366 16142313583009705360 14443584368466098465 10785288549825811062 18154198973096679248 1912533987306801535 3113690597284728973 1979627464861585546 5001303597984478561 2357247630379806718 6527353657600250283 5118299670938601353 9947222386038074565 3386604015632179458 1187403338254683275 411498454213118528 7800883207266047092 11255457275241315509 9559692003852149465 4824201160998319739 9916266366152243562 8177078416449579265 13762013161720475089 10301104389919126704 15578834520604825823 9839384266953133319 1720934640279135565 4930311906803587677 9754347217212678149 7823813717117177653 6302441438203643252 5156265673075296808 15900869897213061965 12577388466952828941 17765703355458019702 13157015261275350965 16653501902571976723 14811899917378457812 17831881838956478805 4488691702237445857 17807778390111511462 2636536049257110983 2082898398587264223 13180074483549650719 12683344958500728942 15209323052982418032 11122591727207537635 8681530160718271477 8339946121525895507 10790058832510638288 12213463767116623735 13916328777557116866 8918685890474785780 9989540133822141420 18411338575610504118 15475352968859790978 11586750615857599012 16447852739486192357 3290088657841748166 4313815041408848686 4582900042905290962 17829931062316742009 9893724867217680618 4066990436884694315 775552573880214963 4546157911421673253 9059352376252440074 16561292219863007403 18266464684049342799 15852795374028125540 3959961136091455968 264865938690879087 13960515316165716462 4838354233528806238 7076963503105463160 9009150987464322438 13998650563042446830 1860090715999596244 16201743852031881731 9503125218225270470 7076993337993974798 8148269908962102061 4336896113154295074 3528530938618922327 9034603712221098404 16842938798237971686 3014308385321433649 980711280478176381 8828779502061536579 17305969580704122330 14332520692968029772 2978933679227153576 7758994628523173284 534484334858466932 10049579960236021316 5885800611093880314 1095387670066979146 308740231119617027 2014064696505692895 17851821354807511931 1231452632355564370 3715837613264390705 2600377129852618808 4629069766322718073 2451895389378630584 4147587318197198232 8113418909947088202 462710501906805037 1735736878700665609 5014096735052657906 96063849634206302 16516248358901120748 4220291999280856561 18167934584980226987 11887572836257191632 10011655321138339827 12167856257548896987 13695794898184012772 14544550925817273617 17565879332141757963 18163001617568090402 7353846723928369501 1118738337613185858 3781600792435087495 9170439246994839234 17875890922075965524 1887290279779013776 221
next_genome_id: 10000
next_species_id: 39
threshold: 6
innovations:
  next_node: 10
  next_innovation: 16
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 8, 12], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13], [9, 6, 15]]
  splits: [[0, 6, 9], [2, 5, 7], [2, 6, 8]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.507464844257621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36544021027930584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5288247590188699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.31141381762694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7023416459190149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.052121198225685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6696701744559856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3066276751984268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28795803998962133, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45101583396721334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446155594006991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.452429856653362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5376169997075744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0307106579509462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.664798079958745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.819426251833691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5267698178681957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5288247590188699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3094057840830111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0842245742668648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3806616987384377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21224292668677025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0307106579509462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8304669232710475, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.341988286726022, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6764569394578515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4528928926323446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.102865297852687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4809441937284065, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.052121198225685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6696701744559856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9353991107455935, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5755186442621641, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1262859068529307, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.635864575756562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7843369911366049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09978700895040493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0191713441712325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33505517009183555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14499115352240077, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2951718941720957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1923898977829093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446155594006991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8242441883810624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.015661921563371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3806616987384377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.006018964963262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.649527452162863, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.145533738660051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7776113217919479, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7019774850305365, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4656201892283398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8638010588252378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0724900436602973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.536195419165866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0794060922292537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3945812882886846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5740393013505378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.052121198225685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.47835977849486544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8764739568872115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6041652187381866, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.536195419165866, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8022597829766596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446155594006991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.165006071485385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1282590981545124, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6696701744559856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28795803998962133, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6764569394578515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1248234118758988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5288247590188699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8638010588252378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.6919708010615038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.222307893685264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0307106579509462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.145533738660051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3781068833389214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.149777522868983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4656201892283398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.903410414355627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0724900436602973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2951718941720957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39263493479570477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1771277892445746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.251722168408776, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4258382092761083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2947717161142736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5288247590188699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.452429856653362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5740393013505378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3806616987384377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.526718774685795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18883488810358467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.649527452162863, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08147048190729017, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3641294029924538, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06242493417580297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5376169997075744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0307106579509462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.649527452162863, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.635864575756562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.31591619540293037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2577033176569745, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24377637249857625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7175935660061331, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6066152865990424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6372677585020063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.673872393903094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6110831529192767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2592884450140449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0191713441712325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0816347585956183, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.324752331487169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2150706967569347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.74097253583696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18204996988950378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2048902415447247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03993897426170295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.164252414747215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2005966115694746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.635864575756562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7843369911366049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1521939297681025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8739192097387349, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0191713441712325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33505517009183555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.635864575756562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7843369911366049, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2592884450140449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7502260572583436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3806616987384377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.740415264910322, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8081470631118184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14499115352240077, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.149777522868983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4656201892283398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8638010588252378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.998852427174052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.25873134623014, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8296660764176513, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2951718941720957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0003121047850132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.882984257222901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3094057840830111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6029309291457983, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5902989668283466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 6.027253557657096, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0003121047850132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.882984257222901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3094057840830111, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9184027754734622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.287853949716145, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33505517009183555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8754509029703333, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9401705226498887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.102865297852687, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4849622922291784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5740393013505378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3206964795488045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6696701744559856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2951718941720957, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446155594006991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.513821376205053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8023559320860654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6764569394578515, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4656201892283398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.81775848151427, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8638010588252378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0724900436602973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3110078494355826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1248234118758988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1684751624042033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.452429856653362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3609156855656267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3806616987384377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5376169997075744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.684470409724288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5484460934952893, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 6.004329773500364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8002689212889279, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5740393013505378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.052121198225685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.029497711213624878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15126581362605482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.446155594006991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.452429856653362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.3806616987384377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5376169997075744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2234320822909308, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0080658144826042, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.980837255962841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6004079959844144, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4286718379855261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5740393013505378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.052121198225685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48610891928539546, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3066276751984268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28795803998962133, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7546798401103276, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5053522100434256, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6386585446132376, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34566701547305256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8787724324497128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.463506220065122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9489932616616663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0169124066484843, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1593136927263203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.108122317337549, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4025898833922024, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.145533738660051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.149777522868983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4656201892283398, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8374464543267146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6794445346857403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4447317033977587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 7.145533738660051, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.091663142782966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1248234118758988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5288247590188699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.968804963799567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3609156855656267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0340222472036746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0724900436602973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2150304199603124, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.635864575756562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3634189478577333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2592884450140449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6486547610093578, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0191713441712325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2897639284307036, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.075921629749474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33505517009183555, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7303949410079706, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7640184748806903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6203473005805547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7338482041902915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9758854976358223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.48198210835093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3902027903438671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8104741241572397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46959659617222926, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9851881924711325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9815728216054895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6018116230046284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1911981618750755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.05981024357184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3902027903438671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6517597350987916, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8172736991080338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23753097273540807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1573166464976796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3902027903438671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5263318409922206, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.191855252376001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6182239404977934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9563226373648235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8104741241572397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7640184748806903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06670868302538124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303063192713753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6527320725585053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3209093272567547, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41163864918000087, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.329726466199441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6630129668975333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7467730788324498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0555334405994679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.05981024357184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3187040528847607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.304376582869312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4994573997014751, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.6263464159483245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9323079568667098, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7179062834581127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6252100758507695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5774756195858202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9353065571182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18883488810358467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46959659617222926, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7065348980228745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8825513224256542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19076082656425275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6630129668975333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303063192713753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9384794204553584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.038198937921118004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4994573997014751, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.789198614387573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6182239404977934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0555334405994679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.585092461402748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3902027903438671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8104741241572397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42330000726912204, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1921604739551088, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8172736991080338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20795928179253664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7318466480755411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3187040528847607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09631964147731609, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46959659617222926, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.812135955706599, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1653571038956145, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.415499954379215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1573166464976796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.942504529349585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9061315755630115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46959659617222926, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.922370424371318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.191855252376001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8426295382639939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4820578583936752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8979968156710555, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.949530180736018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7640184748806903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5076669328307881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32598079732364305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303063192713753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7695648272140903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2315538952545565, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46959659617222926, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15547213514874358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17138773686574404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6277513115685478, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.061964199188260016, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22668068905040223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4994573997014751, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20926260026605703, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6203473005805547, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2407423778735849, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0555334405994679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.05981024357184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3902027903438671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0824441522745878, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42330000726912204, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4418205435734142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0237864961355954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.415499954379215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3528534521852831, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07210819066505736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.551975289165396, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40777632156480387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.17887749399229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3059946439928654, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3599287035925805, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07700855861533173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.736543979502144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13521969533100753, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9851881924711325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8172736991080338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7382671262116371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6043904186964646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6817695692929012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.36440406710671225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4994573997014751, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 5.6263464159483245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40777632156480387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6229357910978626, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303063192713753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7442272283762643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.716603216124493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46959659617222926, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2099694943648432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8172736991080338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5355387542466055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303063192713753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5497910574280935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8050538732410246, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.028786154637060635, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04098090349656197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7582740207165912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.113641507131833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.17269124872168, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6817695692929012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6973532494611846, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9851881924711325, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8172736991080338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.415499954379215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1573166464976796, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.271764200819433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4994573997014751, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.578404244871789, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8172736991080338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.712051203437365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7303063192713753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.32444746332739904, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7543681144534236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5403647853551099, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24009063798134028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8172736991080338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.339182255814596, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.21899581305382154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.025491670902471175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.444076461529103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8173930771434099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4994573997014751, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9169893739568091, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3777399208755563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9915978655424693, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0207213236532655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.05981024357184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6095753545534595, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4320826559198845, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.9480686652206884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7537107133609837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7179062834581127, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6925121832752942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0531446647329044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9353065571182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4608124375935026, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14499115352240077, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 4.9480686652206884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6161178133480819, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9178698163688317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9494120933617209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6246038214905697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5172259463602562, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.585092461402748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9353065571182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18883488810358467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19163691928878324, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6067533371504268, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15547213514874358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.553202964825446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.342746623133253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2721017612387393, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4132112250180784, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3187040528847607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4994573997014751, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7160106813377481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6895024796479974, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1799477099241997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2260653378712076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.725985849218489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.744183825900194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2615485077289215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6167308923799159, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8079615705713699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2164281317729098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.4464367732909844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.760569640314781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7894261662591622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5140345955359407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2793326863298542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7608763488029527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0160461052785984, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9547395896530344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3326894449976288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7618674055462074, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.29871048399852107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08908358842460343, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7504289083716378, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9547395896530344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5679585239053817, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.427794547394867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0767751934659733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.40222006291064427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4815842132738445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.031069694503694123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.796454192051767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7763573718828423, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.94007465913986, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.009380539522338971, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4385877253211277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.6093170633375773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5518407212793339, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9547395896530344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2169091779591359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.201300681047643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9270076175965056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4027841383588469, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3706349610941721, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.791538276261951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.00792417122002581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1504834848146586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9256459901560868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4021735008245946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6175514061371206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3443664484638246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6525861556211289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2765266230482621, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8716082756854193, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5657256035574975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.6090879325302243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.87572564007139, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04860759789944494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6986676269844434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.548355988597282, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0005443083497012058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5244202082463219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3196459416371649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.428164887950606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8048670389986501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -4.136821313212285, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5933127368552832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7141650700598774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.738257538650794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.834279377221964, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0278912274533138, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11966195643860172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.757910885864411, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.040490020272222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8465428441955263, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29313648829409267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9360217579289777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2811153479361792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01630893178852085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0612368898810158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0184114399361577, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4417075961328454, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5687748389697385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2631824000271688, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.323805840889377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0884653701495646, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6238217271452215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5177899344373718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6954041410418372, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4763556506652982, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9823265950760414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44734356841376854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0439030241385416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9866121173982678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9547395896530344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1898250503564607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48078444574031853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5450430372852157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.767581604981463, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9547395896530344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9581318248161809, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3933730878789807, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5941978029314876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.237289393967768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3276154564992086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.709398461479603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2388043179731025, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08917994337630858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9964065935655191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0174799277053719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3891399235604187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.078144524462436, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3067484188194722, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9650430050392542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3597031730802489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3427665055731557, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3398632571954436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0098463865948175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21916114660295263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.48499965710842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.401221290311038, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 1
    created: 0
    members: [9900, 9901, 9903, 9904, 9906, 9909, 9910, 9916, 9917, 9918, 9921, 9922, 9925, 9926, 9930, 9932, 9933, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965]
    representative:
      id: 9881
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 4.840397959951301, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1871636079244945, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.0905649321067314, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6203473005805547, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.124518398750726, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9758854976358223, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.4107699218153393, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3902027903438671, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8104741241572397, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.017918915589644036, enabled: true}
  - id: 37
    best_fitness: 9.845807202266688
    last_improved: 98
    created: 98
    members: [9902, 9907, 9911, 9913, 9915, 9920, 9924, 9927, 9928, 9929, 9931, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9813
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.745858957859886, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5044700260475188, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.1006199249552016, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4076159246708965, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.187476074002193, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2922035096701283, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9046686480977617, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.07871910979469421, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1664927317759608, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.680869287747368, enabled: true}
  - id: 38
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9905, 9908, 9912, 9914, 9919, 9923, 9934, 9935, 9936]
    representative:
      id: 9905
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 5.549762134066899, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.061234621564653, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.28741393453784303, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.135469412142438, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0172628596152897, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5755186442621641, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.896193477665193, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.2988185568951263, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8744461621469982, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1262859068529307, enabled: true}
champion:
  fitness: 10
  generation: 1
  genome:
    id: 176
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7627683379937562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5019890758877825, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3420083151119988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2187171429902508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4941926716511882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5449167417610489, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5825038562905132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35266795962169173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9558245226593578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16838346391740933, enabled: true}
history:
  - [0, 0.0067346770049018425, 6.734677004901842e-05, 0.0006700919012848173, 0, 76, 1, 6, 10, 0]
  - [1, 10, 0.1714885894991679, 1.027830057370921, 0, 176, 1, 6, 10, 0]
  - [2, 10, 0.62549481874632, 1.6568279758690454, 0, 200, 1, 6, 10, 0]
  - [3, 10, 1.15274832635125, 2.0985473540629145, 0, 300, 1, 6, 10, 0]
  - [4, 10, 1.6701652616379372, 2.4380627719389634, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.4522807832263174, 2.068528237095149, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.7643199139217927, 2.430431450348271, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.6291646080046478, 2.088848291248442, 0, 700, 1, 6, 10, 0]
  - [8, 10, 1.92246393086392, 2.2821433272575957, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.4119237099074278, 2.8058370822444325, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.1740333599702515, 2.650278967889229, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 1.832151075250073, 2.531419035478109, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 2.1437567810908043, 2.7398229479640537, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 1.847740277386279, 2.5673998223773644, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 1.837784725694785, 2.2022852311984233, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 2.0706984908670147, 2.520667144537512, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 1.7125979962697908, 2.3034732106161417, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 2.3467140095617722, 2.7433348505137913, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 1.84348571581725, 2.388746834739338, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 2.1853575367468183, 2.4924367033289907, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 1.6084412630908667, 2.144955596125697, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 1.8533291468361526, 2.494420268601938, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 2.388710499466715, 2.9014752287227243, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 10, 1.7723934391455527, 2.4932143901516453, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 2.220418231792238, 2.793023174091938, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 2.1362314150317503, 2.6258994399950626, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 2.047831829164912, 2.6024283112976856, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 2.093596277912432, 2.869613911517518, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 2.095820689753278, 2.720601303421974, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 2.1295635375176207, 2.426407266095551, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 2.4454197097053685, 2.910678542931132, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.765701822820364, 2.4705278975504745, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 2.6057510743919017, 2.7638201453568003, 0, 3200, 2, 6, 10, 0]
  - [33, 10, 2.2274844452466955, 2.41381919724859, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.5481630444627625, 2.7133949015201737, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 2.351734707024224, 2.9823198736423433, 0, 3500, 2, 6, 10.01, 0.01]
  - [36, 10, 1.626471604325294, 1.9592846246895261, 0, 3600, 2, 6, 10, 0]
  - [37, 10, 2.2880516131211253, 2.6103840949866783, 0, 3700, 3, 6, 10, 0]
  - [38, 10, 2.5077971023756023, 2.806295262886799, 0, 3800, 2, 6, 10, 0]
  - [39, 10, 2.0555698797129307, 2.376362959038119, 0, 3900, 2, 6, 10, 0]
  - [40, 10, 1.943000998127068, 2.3212697821419663, 0, 4000, 2, 6, 10, 0]
  - [41, 10, 2.2526480096562125, 2.338331130067296, 0, 4100, 2, 6, 10, 0]
  - [42, 10, 2.3689204929589955, 2.6168449199108994, 0, 4200, 3, 6, 10, 0]
  - [43, 10, 2.4781473479477554, 2.7321284008038136, 0, 4300, 3, 6, 10, 0]
  - [44, 10, 2.0422101800310193, 2.5417495431194017, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 2.6492696736492087, 2.6351442950375983, 0, 4500, 4, 6, 10, 0]
  - [46, 10, 2.939660565207804, 2.787322595046006, 0, 4600, 3, 6, 10, 0]
  - [47, 10, 2.835271559488116, 2.832679536669774, 0, 4700, 4, 6, 10, 0]
  - [48, 10, 2.7248676556595717, 2.7712376437941866, 0, 4800, 2, 6, 10, 0]
  - [49, 10, 2.866272329379663, 2.978019219388383, 0, 4900, 2, 6, 10.01, 0.01]
  - [50, 10, 2.269156236372455, 2.605329749191739, 0, 5000, 2, 6, 10, 0]
  - [51, 10, 2.831315833205845, 3.1868886188409573, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 2.6762412582440898, 2.859223286685451, 0, 5200, 3, 6, 10, 0]
  - [53, 10, 2.88344192791974, 2.924506234319336, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 2.3040356878506008, 2.655173507859648, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 2.447943519263469, 2.36165623749596, 0, 5500, 2, 6, 10, 0]
  - [56, 10, 2.7789399756661997, 2.681165862167993, 0, 5600, 3, 6, 10, 0]
  - [57, 10, 2.5497931186879352, 2.6595826986692366, 0, 5700, 3, 6, 10, 0]
  - [58, 10, 2.2071276347810103, 2.5019844533664353, 0, 5800, 3, 6, 10, 0]
  - [59, 10, 2.3344129879204267, 2.818835782927673, 0, 5900, 4, 6, 10, 0]
  - [60, 10, 2.4137873191178825, 2.8651307496866827, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 2.6791363514306687, 3.0789121896123373, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 2.529027310613972, 2.9638059411429754, 0, 6200, 3, 6, 10, 0]
  - [63, 10, 2.4145138734648084, 2.625492428096605, 0, 6300, 3, 6, 10, 0]
  - [64, 10, 2.55426403286778, 2.6030516594466824, 0, 6400, 3, 6, 10, 0]
  - [65, 10, 2.468751127752352, 2.6054699138629327, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 2.539606065977309, 2.7477363959397714, 0, 6600, 4, 6, 10, 0]
  - [67, 10, 2.6135840810494835, 2.679021909527921, 0, 6700, 4, 6, 10, 0]
  - [68, 10, 2.258182120639145, 2.713783869338712, 0, 6800, 3, 6, 10, 0]
  - [69, 10, 2.705570239896153, 2.8986007817154387, 0, 6900, 3, 6, 10, 0]
  - [70, 10, 2.938510297351803, 3.3147869783356203, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 3.0940856369513314, 3.1407820433248568, 0, 7100, 5, 6, 10, 0]
  - [72, 10, 3.068230645083773, 3.169625191178088, 0, 7200, 4, 6, 10.01, 0.01]
  - [73, 10, 2.8165277835444105, 2.8327608624367406, 0, 7300, 6, 6, 9.98, 0]
  - [74, 10, 3.323814822025815, 3.2312701329519005, 0, 7400, 4, 6, 10, 0]
  - [75, 10, 3.110137085618025, 2.801102878875267, 0, 7500, 4, 6, 10.01, 0.01]
  - [76, 10, 2.710187177611761, 2.80976492463441, 0, 7600, 4, 6, 10, 0]
  - [77, 10, 2.833029828520241, 2.8241320062060953, 0, 7700, 5, 6, 10, 0]
  - [78, 10, 3.015198476716577, 3.0746861843287205, 0, 7800, 5, 6, 10, 0]
  - [79, 10, 3.0616684281805213, 2.857994884284599, 0, 7900, 6, 6, 10, 0]
  - [80, 10, 3.039173356637054, 2.994348673986576, 0, 8000, 4, 6, 10, 0]
  - [81, 10, 2.843171658207323, 3.0870411880831368, 0, 8100, 5, 6, 10.01, 0.01]
  - [82, 10, 2.64900774347593, 2.986717862621064, 0, 8200, 6, 6, 9.98, 0.02]
  - [83, 10, 2.592561133030853, 2.736433248739654, 0, 8300, 5, 6, 9.94, 0]
  - [84, 10, 3.2065648716542006, 3.2655122392302984, 0, 8400, 4, 6, 10, 0]
  - [85, 10, 2.6924772742895278, 2.8184309017909057, 0, 8500, 4, 6, 10, 0]
  - [86, 10, 2.426712068665609, 2.5044142195, 0, 8600, 4, 6, 10, 0]
  - [87, 10, 2.553222518731261, 2.9480543237524923, 0, 8700, 4, 6, 10, 0]
  - [88, 10, 2.3618349208965963, 2.598022891249978, 0, 8800, 3, 6, 10, 0]
  - [89, 10, 3.0560705138200843, 2.982205912464069, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 2.829636510770243, 2.7962257553170993, 0, 9000, 2, 6, 10, 0]
  - [91, 10, 2.891151278386155, 3.2161836066562506, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 2.3412639552141825, 2.8235533247003493, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 2.3861397367083366, 2.547851920112154, 0, 9300, 2, 6, 10, 0]
  - [94, 10, 1.966259768572518, 2.37999190999626, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 2.497404554247534, 2.6893160607963225, 0, 9500, 4, 6, 10, 0]
  - [96, 10, 2.0781489420897943, 2.5025443543627026, 0, 9600, 4, 6, 10, 0]
  - [97, 10, 2.0489078658735163, 2.688624212738369, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 2.720360236325222, 2.742924861610446, 0, 9800, 3, 6, 10, 0]
# checksum fnv1a64 6dbbdf5a51b0984f
