# checksum 05f0ed7f9cb67355
taugait_genome: 1
method: tau-zero
info:
  distance: 0.32030659539495204
  fitness: 2.3605339174799718
  fitness_distance: 2.3605339174799718
  fitness_frequency: 7.602982816342734
  generation: 79
  phi_0: 0.9000000000000182
  phi_1: 0.6500000000000131
  phi_2: 1.2500000000000253
  phi_3: 1.4000000000000283
  phi_4: 0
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
