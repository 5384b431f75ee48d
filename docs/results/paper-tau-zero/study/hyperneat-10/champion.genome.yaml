# checksum fnv1a64 eda7688742201047
taugait_genome: 1
method: hyperneat
info:
  distance: 1.1372895898613993
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.3000000000000262
  phi_1: 1.4000000000000283
  phi_2: 1.3500000000000272
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 493
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.43814808763268087, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.3605418243693346, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.6189272484363636, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.490175809755506, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.15951781321916575, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.0561708945551731, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.24755807498588656, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.534776983746891, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.3892432118320865, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.1596216828660939, enabled: true}
