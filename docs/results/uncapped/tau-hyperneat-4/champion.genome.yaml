# checksum 83a98a1318c67de2
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.597167010975198
  fitness: 15.97167010975198
  fitness_distance: 15.971670109751981
  fitness_frequency: 10
  generation: 95
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 9520
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 3.27461151065068, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8113431990561569, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.4245579992745445, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.850207206656535, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 3.031812452677438, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.224782750885495, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.36832659014696645, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.09401061914119552, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.5675371963036542, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -3.880497423211365, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -2.260824798088791, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -1.7249283080338633, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.638222102154266, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.7622583235128664, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.2340580711399281, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.799783059376435, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.016883379386881225, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 4.6095591739146515, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 2.4469797379253713, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.26581090856955725, enabled: true}
