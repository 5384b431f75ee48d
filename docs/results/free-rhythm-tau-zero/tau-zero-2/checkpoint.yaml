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

rng: 8958705192530431497 10513965462537829155 9387002718355328185 17843029193871638124 8678155794716664538 12791927697166662531 14845503642802383168 8082593678409055541 3602925584203327579 7017207527053865816 11510551636395763803 7634317531242507527 18192568767556656598 13414079551500866730 5967097661803202854 3329512013933461020 12059093550397677279 11637875837539313286 10486852804775007076 11513925262032798793 6262593924478881499 3333781460818308889 3862198378624848415 6305855762063302674 15518043289530675016 9250097463100436316 16294695070652728013 11648640112492479754 13534857557523458274 4753873661901784330 13722829504432323716 5433119968254514419 11983995239713964817 3581020071154098486 15722812514883211498 7151620367215113907 10917544472725322053 5375289724449327925 15508891549514796671 17092233826634075781 4642980204845557064 13129739567647790385 380881818345586662 14243145638445481315 15921421963464588802 10186539567002302407 18289769314813312112 9878543173962047932 13070524840276283489 10064903410893044053 13973899026421249292 5266868145990792346 7568786351975919859 6181343369713619442 620823562065578564 17868423630638388886 6231502882530113545 3775792206097712759 126177554045539667 9706918727800612097 18121008781704520745 2599404617687239002 2238110397214582547 2940803750385583880 12459886624370369045 8963768706639799485 8142577220864538018 4194409053471244527 8796371596165539322 3545265913963435101 6035658221939508955 10193519686880921398 7583272155830242030 8607293265527591970 5949101063997484330 6515040829918539504 511863787027248584 14196384979151870538 5140105828828845133 13985295601117697351 2808968579018374539 5596878819493865040 4049524321410436670 4161948481827804972 4908535462214048109 10302065122351746179 3164325230260274428 9283809336467532915 14074001176103526423 16719712966724234817 8746499636188898672 16240584917961465434 7005868059645689902 13065968681993941396 8641447762033750911 5658917848576926757 18243049375130470977 1251639636666483044 10250988369463358091 13778827935800143626 1625437812862954001 14621138987960964447 5032810669219755659 11827274610443231927 10289696085855208402 15421931027494629057 6212893348451403613 635497082665125234 7379829387087519951 10087386289821363627 14503144963932404343 15495230573933049027 16290225177677138840 15416959580773674132 13982613525382462578 17863114922639928014 15332526967644730935 7239718941943060213 15637561621598867930 18064581768638846416 11667411389182823310 16946051466984149796 5731228612748762478 13173410504284909393 3152544225153687641 4017420394095439344 2409122773024482571 9361780734300455034 16096959986790047718 9635993018430340602 5157344908566642041 17713068882288443129 12195873024445855882 11520490625388345858 12062368010316380583 1134620436791756970 16294657234421768151 3670484491083297313 5600509309202484758 2024388827271422382 17203473614047965113 16754366139561362064 6606494982681120024 9491738011742119367 14491122240207323916 15079244765909415494 10136048856182549826 16599280695936595769 8447879557089524974 4460239519755177234 2142937792107061785 9269661682244575972 8300435367668822630 5132033165323169503 17220005449171336058 268685092495042196 2439681630285351563 2903774309415430722 17596525334327645122 2763249608665701869 14587268160311517014 9276141427217458236 17762947068999136929 16835921243848671210 53190178834837921 965085216764048110 5136632129401898451 997302133843666736 13635326768988369524 7376919158281638979 11763000798413123640 2896250557466782910 2582174344585319072 2261071262781542435 1373950606642202275 10723453501588954446 4577497790468105991 17642868814946559683 18202830120315071850 17323655518665285794 9580928086519009292 2128038077803663488 13830526958690204006 17869797612968422007 2310028161140879808 6282572595734535662 14132383166121865072 1947574612044079527 7648632369418810708 8278483032830317534 17047036459181830936 12361500176007944927 2572952188288766649 1586516736887498740 9260183610451419646 5640349417927196763 8487453218016767484 14729292008379708164 13611740546027948342 9583088069598190427 14901752203602229828 3013493901162755091 12694591476689572088 7439597263200655781 15110149823378081246 7670749797311979498 1808311614993656772 17516164393475256092 11249025521097615654 8646231352546377056 794815846430023833 5156129590858536231 2315325465786156541 3458286024642327159 7131552109613043976 10088407417236878096 8714609107358270155 478273252481396513 10086047020817124988 2516678584108070403 17912733465133590570 3167491320434520719 12754665261134120672 14642907967274368638 8779510692530892298 3233370823433356510 4265334729032538856 3493658712077676065 1152090931241929373 5654069573211525260 11668666653999291897 16274554044252570425 2319160118532490182 14801836198393875254 3564813687245742256 13710846235453422390 16402813014019536642 17158113402095713160 9589714486305267699 17315053853078180838 13625362382656760896 13119730579904671012 18381789719081327821 1320472617538341228 5051522955643248103 2473374040517287388 1563527446567142036 6554803940754134608 17515017864989654922 1046190469148327867 471209674248681241 4442713389446457997 17475571803031874105 13744536702310669564 700337060696041174 1800853022217723885 16455148198791718857 16700226279111412976 16269697993597541689 6405688985591246175 8893177802870028758 13349813923875818297 13141630538740319766 14989590247164998879 16614166166826686145 2806868511688338849 996319712780184406 14125884019881352304 1816046316041948487 11600857580132844552 14485723530561452519 15301910760820623903 4613026340951240766 2912655353298180340 2556250216444951420 14653863848758759160 7727161306391518724 875163352999899907 3277796201508315473 10593308922966947389 4314612222594048604 2512549710072810322 13648447955296127753 14501419264709280365 13303887573426641984 5916245335633718645 11231134874440934710 12803837074149062744 17128952770257915765 12035328758157549316 11006452874479169601 14204165028608294745 10677018162126135311 3660505194788622992 16694748039584629522 2873484814804665974 30174450179521140 3394193660419209129 15826636405294502827 18216353708481512524 7539056748370400127 4216094059317335112 6495069159316388746 16145669540086911253 2843794179742184765 687165191257578226 18119528575158085343 10690150034800339435 13980962540226673117 727683310370630052 6937883802872120076 13533707135135160441 147
next_genome_id: 10100
next_species_id: 148
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 13, 28], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 14, 30], [9, 8, 21], [10, 7, 23], [11, 5, 25], [12, 8, 27], [13, 6, 29], [14, 8, 31]]
  splits: [[0, 5, 11], [1, 8, 12], [2, 7, 10], [3, 6, 13], [3, 8, 9], [4, 8, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.254141340581404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4552348347538437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3836676673821149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.136575793016042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3728478473096652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7819636749314984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2865703783609517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08141459140238899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4446595013596315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9145568850326837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4433618432236712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44483639516547413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17841219849477857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07570766443873694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680320132983951, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1381910707447476, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14946841740549122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8780479047831573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.741671705303242, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9712393746830403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.100063787309785, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6792949513605455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08141459140238899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45758999097550107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9541512471973923, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801371437804419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4154037413906779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.433231218233214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02141766152948449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48560403403621355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9767815877094003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9524959643274354, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3728478473096652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7158621580029974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.0273941775238207, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23779772757282758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17386212713646748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4552348347538437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.556886590270773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3305020409364028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.024602522014433748, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.136575793016042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3728478473096652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8711689079304574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.395864758371965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08141459140238899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.40652179178196424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3725906922670705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801371437804419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0066702859920889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.31265385394696044, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7059462442664388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.433231218233214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02141766152948449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16233239842575242, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48560403403621355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8780479047831573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6052927556505607, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3244236655273873, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4823148413585063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1050709860461214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6415524769563983, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12782583817317578, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0869585340436763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3991586249578152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3836676673821149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8795619533906045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.136575793016042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7485583108778922, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7495232128585863, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.002580456758099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8259906359536746, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.011505448109864536, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.84116969404244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7739406557308275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7489372569668538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9639026382064715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07387528073837585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7393953141384682, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.136575793016042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3728478473096652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2865703783609517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49058365587240194, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6145121133105281, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3476165327207585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44483639516547413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.005086480690740913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07570766443873694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3836676673821149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8780479047831573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.741671705303242, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9712393746830403, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1738628293253659, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08141459140238899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4656775158014881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801371437804419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7059462442664388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.433231218233214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02141766152948449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7947735449564717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.114835975045965, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9468517152729323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6199139779388783, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2028247405427792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6410649539523792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1050709860461214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2061135339895117, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08141459140238899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9208617505088696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801371437804419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0066702859920889, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6042507938812492, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7059462442664388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.433231218233214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02141766152948449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.48560403403621355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9169216059411551, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.947557362394595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8469367870085072, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5598178686045052, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.37790209372295, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5597435667009507, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5487124882656558, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.254141340581404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4801371437804419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2207669412787114, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2427935730162951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02141766152948449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.70832675886431, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6485714455727538, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8416241980384567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2087291120565644, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5301759030905742, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5597435667009507, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2865703783609517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08141459140238899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3735773947596877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9913879642158905, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1553234259408356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44483639516547413, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4926666706088324, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3836676673821149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.26985199944986404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.136575793016042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9483261112956671, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8663223060496101, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4892664549689072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16046432816562728, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.3838938433848424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2220147360120217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.254141340581404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6623464942042063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02597348600439925, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3836676673821149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9856267118766118, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2249890044421597, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3728478473096652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43929171168902115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3355351423780627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.254141340581404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39927455930929084, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9208617505088696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4552348347538437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02141766152948449, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.094692644659637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31418770244012706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.947557362394595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6830410798262527, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2635050168371138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10125915947270192, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5260895126039784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27338058757218864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6913318335529823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.047893739558191, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.847728708380726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4172653043865313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7104020517149946, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.396593877664796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2999904950310999, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07310383045122723, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4159396319848101, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.605972330438443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2582536099161048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5820835812227549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8654531795740081, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41721834196190066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.151496090717856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49480947011669896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44657719989200423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22306841122020643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0970140889749949, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5260895126039784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.637233902565896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1174408817375658, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41721834196190066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.847728708380726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49480947011669896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1582236589751442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19067179857642752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5260895126039784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25889505079152175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5715534911219486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24961227929557028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41721834196190066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.8608683720454637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49480947011669896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.181381004035921, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4740747124832414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7894802194185326, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8354572592520377, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0599601933954284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27338058757218864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8363347788525026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9342454690494724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09697167257394629, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.847728708380726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.127461796282931, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7824383703949611, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22306841122020643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11342475364855187, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5260895126039784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.04224462045180452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5820835812227549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41721834196190066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.847728708380726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49480947011669896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22306841122020643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5260895126039784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0939701947855765, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5820835812227549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1115847796876848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41721834196190066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.847728708380726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.45134576851548214, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3060934059712992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22306841122020643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.164365283795976, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0786868641397593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5260895126039784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27338058757218864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5820835812227549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6923771665974238, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7092036266173689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49480947011669896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.869377994795382, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22306841122020643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.382516050645212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27338058757218864, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06677151028885375, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6207854923579482, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41721834196190066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.847728708380726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.49480947011669896, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7824699871703287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6841956146349333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.418817617763125, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.940053065667575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6702865729405123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5260895126039784, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6185381413522177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5820835812227549, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41834530789339475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.036638032150724, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0608925528559483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8250713295000622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.847728708380726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5366075664436417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09785941560209943, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3042278438342383, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22306841122020643, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.921540086404679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036972053912778025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7198379525731771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5229900793045904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0719897220708664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6515893579439199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1965081952730587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8298425885953984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0353321380081029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29171061060262027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16011420680190613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036972053912778025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7198379525731771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5229900793045904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3921231593991965, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6515893579439199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6134312356663087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8924484958852946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7094425492250303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.057536278051573575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16011420680190613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036972053912778025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7198379525731771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5229900793045904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0719897220708664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6515893579439199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6452141789152355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9158914727006282, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0353321380081029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07403143866192394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2030808778912183, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16011420680190613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37907952281386315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7198379525731771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6261784536258648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0719897220708664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7114081932950115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25029413559602043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5437226184460853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0353321380081029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8299716027387776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16011420680190613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.080749090368741, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8125658175995748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22107034756778432, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47492367583784656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7198379525731771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5229900793045904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0719897220708664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.817074691714288, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7114081932950115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1965081952730587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4379069012849195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7375539267931946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1785162344131672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3983288580817139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16011420680190613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.279966303265435, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5362334961396034, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7198379525731771, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5229900793045904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0719897220708664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9200663928043706, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8654219846541837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1618957728586692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8298425885953984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0353321380081029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29171061060262027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16011420680190613, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036972053912778025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3536366945779488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6261784536258648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0719897220708664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7114081932950115, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1965081952730587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7375539267931946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42761145781256527, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0353321380081029, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29171061060262027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32462432415154635, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6182069291989811, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8125658175995748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.036972053912778025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5296889961413359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.034922537875845094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16394521661087288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6515893579439199, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1965081952730587, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8298425885953984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.429779690081652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8078766344353758, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12527428335748647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29171061060262027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5235063838896217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5738747261543666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.790521636216003, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07725124462139166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.74859357247101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.385230341303573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0668916675614217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16137563965958995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6767105645325153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7033574987494491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7437809223161405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07136851976087505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9355684402625672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8597841976820446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2602786275964152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8897304513439346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9613580785136373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19531908341305293, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07725124462139166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2621065387677845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.750475358351697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0668916675614217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16137563965958995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6320465721670128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7033574987494491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42441850613010046, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7437809223161405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07136851976087505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9235913173700623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8597841976820446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2602786275964152, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07399143566261013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6907692916481714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19531908341305293, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5801707224135018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13150495071116522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41719336992307143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.385230341303573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6391218610552662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.349586324109906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 4.089403837109658, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1317029852368918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0754237456473206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3291719981132925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.142279306276979, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8372337099738303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7429744032218351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16896896156019148, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05771495084639222, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5221395550731311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.26213911597261796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2534664681299272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7902627992373012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6391218610552662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5797248776797077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3548856041124092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9343675134203638, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.596124307408335, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42552659000571486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4643992959593069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.368473314161041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7429744032218351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05771495084639222, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5221395550731311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3560728292833123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13009957236402891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11092769178316991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.720056488974097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4269888645132616, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8360055411437606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6373326124816046, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9691356234122344, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3291719981132925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4643992959593069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.308142388500939, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7429744032218351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05771495084639222, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7554064124576685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8231503706057914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7057799807995397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7296865469089004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9699038287800085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40226144539565184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.009337751651930182, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06413301926855675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3146004721512554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39179519211052743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15965088337367433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8188374120803463, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8161545856075847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36395572867207443, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.806446384081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9613580785136373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29117069849172145, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5681966325749622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.74859357247101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.385230341303573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0668916675614217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16137563965958995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6767105645325153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4616694587211088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.005662028077190795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7590275094065422, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07136851976087505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9303352867545867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8597841976820446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16393851607156823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8897304513439346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9840302646195489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19531908341305293, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7554064124576685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3560728292833123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32199755254944157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11092769178316991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6391218610552662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.332054542129246, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8522046230590326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.195807084151065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.814999145334889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19318417487038772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.60325286309537, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4694020766453921, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.4551084878726135, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.506440294645955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5139278262351255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.512715989964994, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4290351367595775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.74859357247101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27897095223447455, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2460031946980805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0668916675614217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40226144539565184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6767105645325153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7729720594551854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.814999145334889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5319849063759432, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6260531724391984, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8597841976820446, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3862968582466124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.770486494126791, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0343008240386706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19531908341305293, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5801707224135018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13150495071116522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44785941923917916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.385230341303573, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2936835216657755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.349586324109906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7852500861848197, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4697342242073219, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0754237456473206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3291719981132925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.41606649806005624, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6871911063639253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4676708171422246, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8727538897760287, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29174487061099574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05771495084639222, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7554064124576685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.96370998566294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9646021215049081, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2460031946980805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8238437353496132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9523521501910923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40226144539565184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.0074410199592667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8082437729457157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24580848925735166, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.031096114031976707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8864377585946714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15965088337367433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7713442772661606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8161545856075847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07577332790016678, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1948326838064687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9613580785136373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29117069849172145, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7554064124576685, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.74859357247101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.740783369149541, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1418244981437569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7509049490695744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2885283869490687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16137563965958995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.013702088829596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6436675530911177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6574306263521819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8864377585946714, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9355684402625672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3892200605777067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8161545856075847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5793348417204911, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8271261980485668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9613580785136373, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29117069849172145, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07725124462139166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3560728292833123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32199755254944157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22255404542747909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6727414933622278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16137563965958995, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7033574987494491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2138277928396697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8255475384480213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4643992959593069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7429744032218351, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2117927739191123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41201186640143056, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5221395550731311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3560728292833123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32199755254944157, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11092769178316991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6391218610552662, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.349586324109906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3654327179544098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2138277928396697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3291719981132925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4643992959593069, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8143244859242538, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.18525652731477238, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8753473882336061, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24309746307611152, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6516149879982703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.74859357247101, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09084146868837373, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5033094331709016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7296865469089004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30023676899619234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40226144539565184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.349225510626693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.814999145334889, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39179519211052743, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15965088337367433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3892200605777067, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3777272659925204, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.806446384081, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5704016502634788, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29117069849172145, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2198270845066594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28532450481275573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3223944045418614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25909397281023844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8136559191981774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25354953506272526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6461570287636773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6713393257411053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2865089707788657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3540338018826763, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9344216463578173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28532450481275573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0240475263255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02407902841525411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5275602964697654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6818532533107836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.841665203634724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25354953506272526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.206270308493715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5063627666148434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6461570287636773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9373415847422615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.192990548404089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2865089707788657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.174720448870535, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3083576035030502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2198270845066594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28748597878457827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.28285395616786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.040967555561035596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5100397158257768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21725353846323858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7837205145577822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.153606825801803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.034793561599636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16426377029196682, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.2841405142685987, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7074869603098675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2198270845066594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39348454539449895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8107223446386493, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.05815762921891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9993758838540396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8136559191981774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21993451231823752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.749167740746958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6461570287636773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6713393257411053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4760221880232263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8358073113283977, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7923826373309334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0109971943745009, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46226578994680595, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3223944045418614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5551278254972913, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8136559191981774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8304663779680163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1585935189588517, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6461570287636773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.348424277032317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2865089707788657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10792561580021465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8801039686933056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7890721580419362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9747188673649991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1932437814606542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15649536332201827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6818532533107836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11488326168980319, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7650414314511037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.21303258591793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.940575354975454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9373415847422615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9593108036453097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44416233683222517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.174720448870535, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339450834310772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9178031897879821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1772718957907447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3223944045418614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5817269364988158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02407902841525411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2074462288807006, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6818532533107836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.400831143634905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07838181785322496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.230656390513935, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8723632596858857, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7872952588903717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8442697923720627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3824041469736764, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2198270845066594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28532450481275573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0240475263255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5606052318431942, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02407902841525411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8136559191981774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22156593552196996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9898546494838476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9373415847422615, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9593108036453097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8531448975087994, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7575811042438643, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7339450834310772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.238131559184447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1772718957907447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3223944045418614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5817269364988158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02407902841525411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.2948902951546537, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3465085744382395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6818532533107836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.06729409530975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10290767370583104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5960955182600283, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6363149948541915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5747081084519223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.756606115078667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7872952588903717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.604821574980768, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8442697923720627, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08617247851762844, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5036695831774531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2198270845066594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28748597878457827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.487567798640913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4346645759224863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.040967555561035596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25909397281023844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9332247567143479, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8898230164105956, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21993451231823752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.657703332154829, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16426377029196682, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.8198826838289617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.510672268337147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8358073113283977, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3083576035030502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2198270845066594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.28748597878457827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.487567798640913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.44446541466531614, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.040967555561035596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25909397281023844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8136559191981774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9043886257194862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3620510501585663, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.153606825801803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.034793561599636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16426377029196682, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 4.23309305944275, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7053088777162406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6982021191565821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6668088266737989, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4439860271122673, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25909397281023844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8683368781762875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36924063854008676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04255025995691253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49860420143574813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6461570287636773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0898559978733893, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2865089707788657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9344216463578173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28532450481275573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7958990332922138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2912420107653628, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02407902841525411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6131378405156944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2825227485066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.284604699575922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8566739424498162, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.683900244945071, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.940575354975454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6713393257411053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9593108036453097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15191352113836043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8372198943920528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1772718957907447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0240475263255, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8743543182567346, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.02407902841525411, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.3302467791907175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6818532533107836, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8915833907374511, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0599756109978937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2202290092725407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9593108036453097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5745351398185895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.174720448870535, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.058397853199284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7748719071617736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.445142824919837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.040967555561035596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25909397281023844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9847151475106917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8136559191981774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9919200457488846, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.25354953506272526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.153606825801803, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0478677391372315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.034793561599636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16426377029196682, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9728831636907964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2865089707788657, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2198270845066594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28532450481275573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3223944045418614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.05815762921891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25909397281023844, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8136559191981774, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10296762531541642, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.391805075659702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9050449907674638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6461570287636773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3682075576739896, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.510672268337147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.170065631030904, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.042892792722372, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09882865103620542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2366274487438886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4465999137393608, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46600804015593955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9360274285471142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2768937639692455, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3167621563247023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.609650393086175, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5094892324147007, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4768599270379959, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2449363103364037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8822878302751263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4498191328779128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5364690075160778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.364091238214295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7832954003266095, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5801069708744648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5224413559475558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.539257039103697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9251591634189154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.571241940630955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7501573014951869, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8776927263279098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5783958012370958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3210525385987053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3586333887815888, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11483217519790317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17738280128443534, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6420264797383155, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6304066011476963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.377320489634834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10644890375283289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.46328380583010276, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7545972104843801, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8024201151545186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.893382338658096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1062065696821253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2526561042215697, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02507219862907878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.730480838318114, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2104280370542804, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8990981199541469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06478212566038566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.141870762878515, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.732547935463283, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18278773275543259, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7110519540343557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.697194613483297, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4611393541762054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5985006345297996, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04817584322148033, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7694708494076037, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5338081604799283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17850837772681316, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0637295915589935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2723521822482788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4208050120492113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7302976784166321, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.129614942333625, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.29704504060639364, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.047717607645920035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0766956031024386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3502444678360149, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.557175048800252, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.050752395185696186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9734113798757364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9160599634266213, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.781700356308911, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20952815910802786, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.21817378860340214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.9377176729140904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6099646967685275, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2112568565846564, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1948326838064687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20017177740155, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.04828421439210007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0598816977144805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20588828371619006, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5662704763503915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7416581187599164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.007306685841716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3369212870003919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0664893135519169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7783474211080297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6745520612104983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5578338590611605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08154959388545407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.0291101212863545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7021284987817311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8874718837873451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6068626811766469, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7842790506849087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.798733043684589, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1895527242760666, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.007306685841716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.182393362210804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3369212870003919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9380990554716144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7783474211080297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6745520612104983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2807620177676768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08154959388545407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5112743000292427, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8221065980571716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7021284987817311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8874718837873451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6068626811766469, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37478759333221934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7505652081563292, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.671388949578216, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7416581187599164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23789352519016632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0664893135519169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2320882846628709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7783474211080297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.205911239747308, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16340151305896689, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4278633851196494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6107387588431015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6610300490316208, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27464528444181213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5060548540281586, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.024960802405235, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5906392565605696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8861486300136742, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20278488944990625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2256816274964553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.28417940820292, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6032234539756824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8184169877284624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6304909359683759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.0291101212863545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6662987732790744, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3030453548002883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0958785591237534, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.727787531913946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23789352519016632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.045673775316684, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8169511466913345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7837584345997262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8565133699513483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8184169877284624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4278633851196494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 5.163450596508577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8118376711571964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4322907294943672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2416505921872345, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6094202653233807, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7647263037482006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9793501988557707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1782503903329296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7839753032831622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9499181250477635, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8184169877284624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1393567743832415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188271882301233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8822536954340554, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3030453548002883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3075349803392062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.798733043684589, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23789352519016632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23027317117039492, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3105414444090804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7837584345997262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8565133699513483, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8184169877284624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4278633851196494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 5.163450596508577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9574581461752415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7358511093160954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4322907294943672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5060548540281586, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08144082834030669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8820003079747994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2814967290894181, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11626041038613433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8184169877284624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4278633851196494, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23960260445728632, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 5.37635032281359, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8118376711571964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6281302800264015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3295377522265883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5060548540281586, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7416581187599164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3369212870003919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0664893135519169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0562572942871116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4839005373363856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.745478680417724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2842868972350884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.613848437130548, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8118376711571964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8874718837873451, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9067816503563586, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4322907294943672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5060548540281586, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5122562274839075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5906392565605696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9793501988557707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7839753032831622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.5174085173328136, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765464701525377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1744944140448068, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6188441600640064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.0291101212863545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9574581461752415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5951380878779742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1701520937159402, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.798733043684589, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5971226050946317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.007306685841716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3369212870003919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0664893135519169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7783474211080297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7837584345997262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39783340235199083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08154959388545407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.0291101212863545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7021284987817311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7294196064125994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7842790506849087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5060548540281586, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.422909568443024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5906392565605696, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7833142956937678, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7837584345997262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3730249343918387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29873156454687416, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 6.809313987799755, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8118376711571964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9456544252298973, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4322907294943672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5060548540281586, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7416581187599164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.007306685841716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.015663165688641845, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0664893135519169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7783474211080297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6745520612104983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5578338590611605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08154959388545407, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.0291101212863545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7021284987817311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27254807011687243, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6068626811766469, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2110758795565064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3505616381142868, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7416581187599164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -5.283098569714584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23789352519016632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5547242165619726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.12689309415110328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8169511466913345, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6745520612104983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.534564400160223, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5578338590611605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.48573212236967717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26547851062007166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7148337315946427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7021284987817311, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1276223266650629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4322907294943672, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.8393515371783153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4555221075559013, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0226497360619469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.007306685841716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3369212870003919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0664893135519169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7010770938911723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7783474211080297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9431725093698036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8869572805178298, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4324852241460465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.395133150967293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1543408400592126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6086571159468444, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6068626811766469, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7842790506849087, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.949578945021253, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.798733043684589, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8695136527470881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5628879074414874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9793501988557707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7839753032831622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6745520612104983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37820556823718066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8184169877284624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1393567743832415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.0291101212863545, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9574581461752415, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.798441142327726, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3030453548002883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2528741912039645, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7614564544591079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12028100276130597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15915355085725202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.68859044874105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994496274515779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4480546319850567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1036626133473892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44574903843571817, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7614564544591079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.069844657019008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38063880056529387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12028100276130597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.201250685511235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994496274515779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4480546319850567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.02925829909267652, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0741971348913476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6120336600030725, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8207995870397906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8999195437957386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49547647257158023, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8756816594057293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7347224029220567, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994496274515779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9122440538300473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7435460032629784, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.455509976642414, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3945818229076351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3722185683034597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1325699953327089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4909266839019504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07782182954396138, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4695202523132253, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11306086636335214, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8288646633369681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7704827111112218, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19173171080537837, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7614564544591079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9463621876581771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.41642887658888406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08208885532309221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12028100276130597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15915355085725202, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.68859044874105, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994496274515779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5838951311752284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4480546319850567, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8745463972815772, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.576726343782766, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9639629918810511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8999195437957386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14454168558452274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8756816594057293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19133560056652898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994496274515779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9122440538300473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2547483879204961, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44574903843571817, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8999195437957386, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.56146302117015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.8756816594057293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.20818834779466644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9122440538300473, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1036626133473892, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44574903843571817, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38663313643200314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7489788897049541, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7397098891462346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8461118933080222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4909266839019504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.954168656691327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6645279777738828, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4695202523132253, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37612583383337217, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994496274515779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7704827111112218, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16243909500321174, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.44574903843571817, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7614564544591079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8431664876534852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34261291722531173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.927751105459829, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1744509922288358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9130780002706196, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5071578231480881, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3743823815977695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.994496274515779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0922921987015386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7871534969509644, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2562858870042501, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6023568179482481, enabled: true}
species:
  - id: 88
    best_fitness: 2.3605339174799718
    last_improved: 79
    created: 56
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2865703783609517, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08141459140238899, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6145121133105281, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.4552348347538437, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3836676673821149, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.19372312174517403, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8780479047831573, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.741671705303242, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9091710304597098, enabled: true}
  - id: 116
    best_fitness: 1.6898265817498626
    last_improved: 91
    created: 76
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023]
    representative:
      id: 9913
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8360994863293234, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.216783920515535, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.27338058757218864, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5820835812227549, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.4479330546783533, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.43746089234896945, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.316592698220884, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.41721834196190066, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.0738119948065386, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3526176466110629, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.49480947011669896, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7924770046974596, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.7605498152410486, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.7670652727190626, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.091086057986263, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.643051809756678, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.22306841122020643, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.150704227018856, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6017505329224941, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3678092294758873, enabled: true}
  - id: 125
    best_fitness: 1.6898265817498626
    last_improved: 91
    created: 85
    members: [10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.036972053912778025, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7198379525731771, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5229900793045904, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0719897220708664, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6515893579439199, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7533585011897075, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.750185646690917, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8298425885953984, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.09118017645520893, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0353321380081029, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7645770302012687, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.9860768011182857, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16011420680190613, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.0340354650919616, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.21503915947692884, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
  - id: 130
    best_fitness: 1.6898265817498626
    last_improved: 91
    created: 90
    members: [10032, 10033, 10036, 10039, 10040, 10042, 10043, 10044, 10046]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7554064124576685, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.74859357247101, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.0588994101441942, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -2.2348317869841283, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.7724420324868078, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.332054542129246, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4363718951580106, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.38947583960818644, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9136257112419698, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 5.134332204705701, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.41747713410921694, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6630983431122404, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6478639391334027, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.20946685306405977, enabled: true}
  - id: 131
    best_fitness: 1.6898265817498626
    last_improved: 91
    created: 90
    members: [10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10059, 10060, 10061, 10062]
    representative:
      id: 9943
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7339450834310772, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9178031897879821, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.1772718957907447, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3223944045418614, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5817269364988158, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.02407902841525411, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3465085744382395, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6818532533107836, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.8915833907374511, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.6363149948541915, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5747081084519223, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.756606115078667, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.7872952588903717, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8442697923720627, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2017257830171657, enabled: true}
  - id: 140
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 97
    members: [10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.47588583103270116, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8829620451565567, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6563202038588556, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7081285721395341, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3733976426249648, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.548991502927602, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.377032508881779, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.2970731838229609, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.2284949921881736, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.22700372600525814, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.13533808242283107, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2285127920939952, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1031669183618096, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.28753432444596627, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9436801268626485, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5574048098384079, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.38952333296232816, enabled: true}
  - id: 142
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 97
    members: [10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6994805301828143, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.3384582787569546, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.23789352519016632, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.48573440184570704, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8169511466913345, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7837584345997262, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.475609815628926, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8565133699513483, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8184169877284624, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4278633851196494, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3610818675093512, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 5.163450596508577, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8118376711571964, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0604611304888145, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8970529156327567, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4322907294943672, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7655061721567542, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5060548540281586, enabled: true}
  - id: 144
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10034, 10035, 10041, 10045]
    representative:
      id: 10034
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5801707224135018, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.13150495071116522, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41719336992307143, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.385230341303573, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.6391218610552662, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.349586324109906, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9592448610453239, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 4.089403837109658, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1317029852368918, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.0754237456473206, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3291719981132925, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.142279306276979, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2355554911691526, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8372337099738303, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7429744032218351, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.16896896156019148, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.05771495084639222, enabled: true}
  - id: 145
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10037]
    representative:
      id: 10037
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7554064124576685, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6096512714712228, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8231503706057914, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7057799807995397, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7296865469089004, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.9699038287800085, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.40226144539565184, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.009337751651930182, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.06413301926855675, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.3146004721512554, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.39179519211052743, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.15965088337367433, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 4.188739940705788, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8188374120803463, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.8161545856075847, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.36395572867207443, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.806446384081, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9613580785136373, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.29117069849172145, enabled: true}
  - id: 146
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10038]
    representative:
      id: 10038
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5681966325749622, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.74859357247101, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2790332888253513, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.385230341303573, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.2689017963568678, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0668916675614217, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.16137563965958995, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.6767105645325153, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.4616694587211088, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.005662028077190795, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.040502973800907394, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7590275094065422, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.07136851976087505, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.9303352867545867, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2223298189012884, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8597841976820446, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.16393851607156823, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8897304513439346, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.9840302646195489, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.19531908341305293, enabled: true}
  - id: 147
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10058]
    representative:
      id: 10058
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2939183219053213, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.6982021191565821, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6668088266737989, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4439860271122673, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.867339416747573, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9447176220405149, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25909397281023844, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.5962958156056146, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.180419015848717, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8683368781762875, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4167524398502143, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.07611047553325864, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.36924063854008676, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.04255025995691253, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.49860420143574813, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.6461570287636773, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.0898559978733893, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 3.286113332435431, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2865089707788657, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8768762860080095, enabled: true}
champion:
  fitness: 2.3605339174799718
  generation: 79
  genome:
    id: 7913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.194931764161728, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8265032615241246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.254141340581404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6653076151287551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.410461036375034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4552348347538437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7557932529056846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15202482272884832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0033672531142377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03385550443681809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3836676673821149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7934965094255213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9380489349235939, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2030780725528496, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.136575793016042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3728478473096652, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5513809374951795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5445561275736568, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44108851533506366, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9326282757034519, enabled: true}
history:
  - [0, 1.6898265817498626, 0.03141672122526496, 0.18608306604003363, 0, 4, 5, 6, 20, 0]
  - [1, 1.6898265817498626, 0.09407101540222118, 0.27568532660872447, 0, 100, 4, 6, 20, 0]
  - [2, 1.6898265817498626, 0.18047084114076026, 0.2791028322799246, 0, 200, 2, 6, 20, 0]
  - [3, 1.6898265817498626, 0.20699365176327356, 0.29472833925492953, 0, 300, 5, 6, 20, 0]
  - [4, 1.6898265817498626, 0.2883193547344758, 0.32731784209554793, 0, 416, 5, 6, 20, 0]
  - [5, 1.6898265817498626, 0.315734928886918, 0.342532332000535, 0, 500, 6, 6, 20, 0]
  - [6, 1.6898265817498626, 0.3242138601015019, 0.3539668695412876, 0, 609, 5, 6, 20, 0]
  - [7, 1.6898265817498626, 0.3658210385580205, 0.3714354137437784, 0, 700, 5, 6, 20, 0]
  - [8, 1.6898265817498626, 0.3563228270358722, 0.4030733990363939, 0, 815, 7, 6, 20, 0]
  - [9, 1.6898265817498626, 0.3977587062671347, 0.42759214571536636, 0, 900, 6, 6, 20, 0]
  - [10, 1.6898265817498626, 0.4417827211191605, 0.4538594581473032, 0, 1017, 7, 6, 20, 0]
  - [11, 1.6898265817498626, 0.3911781200350882, 0.4554622568397572, 0, 1100, 6, 6, 20.01, 0.01]
  - [12, 1.6898265817498626, 0.4577989150334708, 0.47667676210432963, 0, 1209, 7, 6, 20, 0]
  - [13, 1.6898265817498626, 0.5075488259562018, 0.5106714015605376, 0, 1300, 10, 6, 20, 0]
  - [14, 1.6898265817498626, 0.5552975249497827, 0.5721456492096082, 0, 1400, 9, 6, 20, 0]
  - [15, 1.6898265817498626, 0.6041922228579366, 0.5515528128377725, 0, 1500, 8, 6, 20, 0]
  - [16, 1.6898265817498626, 0.7207872174439545, 0.5827866261819511, 0, 1600, 9, 6, 20, 0]
  - [17, 1.6898265817498626, 0.6221409640591162, 0.5769639407735636, 0, 1700, 9, 6, 20, 0]
  - [18, 1.6898265817498626, 0.6892385965768016, 0.6435449768056993, 0, 1800, 9, 6, 20, 0]
  - [19, 1.6898265817498626, 0.690256783453114, 0.6793531457688332, 0, 1900, 11, 6, 20.01, 0.01]
  - [20, 1.6898265817498626, 0.7102336505062548, 0.6321971630783245, 0, 2000, 12, 6, 20.01, 0.01]
  - [21, 1.6898265817498626, 0.7350264148808668, 0.6385807024541822, 0, 2100, 15, 6, 20, 0.01]
  - [22, 1.6898265817498626, 0.8290216396774508, 0.6928968911977806, 0, 2200, 14, 6, 19.97, 0]
  - [23, 2.0015036976789946, 0.8634922249777515, 0.6458824831992286, 0, 2317, 10, 6, 20, 0]
  - [24, 2.0015036976789946, 0.7815890233997789, 0.6826361948679942, 0, 2467, 11, 6, 20, 0]
  - [25, 2.0015036976789946, 0.8190530015536283, 0.709986327189011, 0, 2510, 9, 6, 20, 0]
  - [26, 2.0015036976789946, 0.7216095687422274, 0.6635440208851887, 0, 2603, 10, 6, 20, 0]
  - [27, 2.0015036976789946, 0.858726545688644, 0.7012730509703122, 0, 2700, 8, 6, 20, 0]
  - [28, 2.0015036976789946, 0.8075092377553342, 0.7147408540104754, 0, 2800, 11, 6, 20, 0]
  - [29, 2.0015036976789946, 0.7233565534959936, 0.6693350902578598, 0, 2900, 10, 6, 20, 0]
  - [30, 2.0015036976789946, 0.7386145864930203, 0.6981807697162391, 0, 3000, 9, 6, 20, 0]
  - [31, 2.0015036976789946, 0.8217612631511159, 0.6752609505281106, 0, 3100, 10, 6, 20, 0]
  - [32, 1.6898265817498626, 0.6406953751165345, 0.6308333376369986, 0, 3202, 8, 6, 20, 0]
  - [33, 1.6898265817498626, 0.8024037605262545, 0.6688317808684073, 0, 3300, 9, 6, 20, 0]
  - [34, 1.6898265817498626, 0.6981962827715763, 0.6476069961804086, 0, 3400, 9, 6, 20, 0]
  - [35, 1.6898265817498626, 0.7520122187864144, 0.6622287740555417, 0, 3500, 7, 6, 20, 0]
  - [36, 1.6898265817498626, 0.8007983682958749, 0.6753456205441148, 0, 3600, 11, 6, 20, 0]
  - [37, 1.6898265817498626, 0.7645209365473026, 0.6721457738525832, 0, 3700, 11, 6, 20, 0]
  - [38, 1.6898265817498626, 0.7854161170541656, 0.6583131786742175, 0, 3800, 11, 6, 20, 0]
  - [39, 1.6898265817498626, 0.8588393874505056, 0.7261880168341229, 0, 3900, 11, 6, 20, 0]
  - [40, 1.6898265817498626, 0.7311652776228095, 0.6388383118862404, 0, 4000, 8, 6, 20, 0]
  - [41, 1.6898265817498626, 0.7423435504103787, 0.6601935225385892, 0, 4100, 7, 6, 20, 0]
  - [42, 1.6898265817498626, 0.6940150099219805, 0.6201246881029678, 0, 4200, 6, 6, 20.01, 0.01]
  - [43, 1.6898265817498626, 0.6248460432863098, 0.5663108841843069, 0, 4300, 6, 6, 20, 0]
  - [44, 1.6898265817498626, 0.6012797202253874, 0.6596184985926754, 0, 4400, 4, 6, 20, 0]
  - [45, 1.6898265817498626, 0.7164602040205509, 0.6229681945948776, 0, 4500, 4, 6, 20, 0]
  - [46, 1.6898265817498626, 0.6225030375871153, 0.6606256795357086, 0, 4600, 5, 6, 20, 0]
  - [47, 1.6898265817498626, 0.721262644456641, 0.6262795393500966, 0, 4700, 5, 6, 20, 0]
  - [48, 1.6898265817498626, 0.8279539980041, 0.6969035944748839, 0, 4800, 7, 6, 20.01, 0.01]
  - [49, 1.6898265817498626, 0.5893417028382546, 0.6729816696742151, 0, 4900, 8, 6, 20, 0]
  - [50, 1.6898265817498626, 0.5972988077712195, 0.6657148386804895, 0, 5000, 11, 6, 20, 0]
  - [51, 1.6898265817498626, 0.6074559157525788, 0.655171372261732, 0, 5100, 8, 6, 20.01, 0.01]
  - [52, 1.6898265817498626, 0.5793724167452172, 0.6254201089631316, 0, 5200, 13, 6, 20, 0]
  - [53, 1.6898265817498626, 0.6559693988263038, 0.6513458774020181, 0, 5300, 12, 6, 20, 0]
  - [54, 1.6898265817498626, 0.7413079346002089, 0.6292693011055575, 0, 5400, 12, 6, 20, 0]
  - [55, 1.6898265817498626, 0.8998080606521455, 0.695966461038764, 0, 5500, 10, 6, 20, 0]
  - [56, 1.6898265817498626, 0.6422876671991367, 0.6484746022494418, 0, 5600, 8, 6, 20, 0]
  - [57, 1.6898265817498626, 0.6604894154763037, 0.6217825639888319, 0, 5700, 8, 6, 20, 0]
  - [58, 1.6898265817498626, 0.705143599852386, 0.6659349338439006, 0, 5800, 11, 6, 20, 0]
  - [59, 1.6898265817498626, 0.642565137448591, 0.6473016672791986, 0, 5900, 11, 6, 20, 0]
  - [60, 1.6898265817498626, 0.5986348188813143, 0.6531948942621476, 0, 6000, 10, 6, 20, 0]
  - [61, 1.6898265817498626, 0.7614752448391596, 0.745645172972353, 0, 6100, 12, 6, 20, 0]
  - [62, 1.6898265817498626, 0.8246914127378534, 0.7394711977942545, 0, 6200, 8, 6, 20, 0]
  - [63, 1.6898265817498626, 0.8106818110823042, 0.6837408745506725, 0, 6300, 7, 6, 20, 0]
  - [64, 1.6898265817498626, 0.8136116045139562, 0.7144357849987049, 0, 6400, 8, 6, 20.01, 0.01]
  - [65, 1.6898265817498626, 0.8339022375673791, 0.7564443901259085, 0, 6500, 9, 6, 20, 0]
  - [66, 1.6898265817498626, 0.9257634940742929, 0.7189796743229949, 0, 6600, 11, 6, 20.01, 0.01]
  - [67, 1.6898265817498626, 0.8863676310927754, 0.7254697928818705, 0, 6700, 10, 6, 20.03, 0.03]
  - [68, 1.6898265817498626, 0.9026952716284597, 0.7562710691543281, 0, 6800, 10, 6, 20.04, 0.05]
  - [69, 1.6898265817498626, 0.8065721148661927, 0.7480447876682336, 0, 6900, 11, 6, 19.95, 0]
  - [70, 1.6898265817498626, 0.8516016751702296, 0.7383970316876173, 0, 7000, 11, 6, 19.94, 0]
  - [71, 1.6898265817498626, 0.7983350203425371, 0.7264793781859898, 0, 7100, 9, 6, 20, 0]
  - [72, 1.6898265817498626, 0.8981447670403572, 0.6731473681369372, 0, 7200, 8, 6, 20, 0]
  - [73, 1.6898265817498626, 0.8001783093660222, 0.7144578094239313, 0, 7300, 9, 6, 20, 0]
  - [74, 1.6898265817498626, 0.8398738102928938, 0.7203765329872317, 0, 7400, 11, 6, 20, 0]
  - [75, 1.6898265817498626, 0.8005560468011413, 0.7025668235514235, 0, 7500, 11, 6, 20, 0]
  - [76, 1.6898265817498626, 0.8003752816866608, 0.7138275212061937, 0, 7600, 10, 6, 20, 0]
  - [77, 1.6898265817498626, 0.8394890992830709, 0.691701005005732, 0, 7700, 11, 6, 20, 0]
  - [78, 1.6898265817498626, 0.7589538975887135, 0.7021592127041134, 0, 7800, 11, 6, 20, 0]
  - [79, 2.3605339174799718, 0.945316368499042, 0.6999844904245544, 0, 7913, 11, 6, 20, 0]
  - [80, 2.3605339174799718, 0.806772721115289, 0.6803526956683388, 0, 8000, 9, 6, 20, 0]
  - [81, 2.3605339174799718, 0.9321502926381577, 0.7033727963986606, 0, 8100, 7, 6, 20, 0]
  - [82, 2.3605339174799718, 0.8476415740789658, 0.6788756538763223, 0, 8200, 7, 6, 20, 0]
  - [83, 2.3605339174799718, 0.8290983905981686, 0.6676316547454253, 0, 8300, 6, 6, 20, 0]
  - [84, 2.3605339174799718, 0.8298419591934629, 0.6024915369308096, 0, 8400, 6, 6, 20, 0]
  - [85, 2.3605339174799718, 0.6765526245920122, 0.6318089039204985, 0, 8500, 6, 6, 20, 0]
  - [86, 2.3605339174799718, 0.6620152625969535, 0.5678426387067883, 0, 8600, 8, 6, 20, 0]
  - [87, 2.3605339174799718, 0.7826267798316248, 0.6376330688552236, 0, 8700, 10, 6, 20, 0]
  - [88, 2.3605339174799718, 0.8411418043575641, 0.6454802809103042, 0, 8800, 9, 6, 20, 0]
  - [89, 2.3605339174799718, 0.6627085717048183, 0.6777762529293963, 0, 8900, 7, 6, 20, 0]
  - [90, 2.3605339174799718, 0.7352815467791239, 0.6524142270373502, 0, 9000, 8, 6, 20, 0]
  - [91, 2.3605339174799718, 0.7883878487839135, 0.6662748635252214, 0, 9100, 6, 6, 20, 0]
  - [92, 2.3605339174799718, 0.8078551753267033, 0.6675890820397641, 0, 9200, 6, 6, 20, 0]
  - [93, 2.3605339174799718, 0.8161599062804413, 0.6616437763925755, 0, 9300, 7, 6, 20, 0]
  - [94, 2.3605339174799718, 0.9636471144888907, 0.6945044956063479, 0, 9400, 8, 6, 20, 0]
  - [95, 2.3605339174799718, 0.8510981033549371, 0.6571573549023099, 0, 9500, 10, 6, 20, 0]
  - [96, 2.3605339174799718, 0.6944124363675744, 0.5479355488081086, 0, 9600, 8, 6, 20, 0]
  - [97, 2.3605339174799718, 0.8993887965986564, 0.6360711458104046, 0, 9700, 10, 6, 20, 0]
  - [98, 2.3605339174799718, 1.0051730069417537, 0.6704459301615927, 0, 9800, 10, 6, 20, 0]
  - [99, 2.3605339174799718, 0.9130006772688104, 0.7297715009480058, 0, 9900, 9, 6, 20, 0]
# checksum 79498db39d8c0e44
