# checksum fd160fc7cf73d571
taugait_genome: 1
method: hyperneat
info:
  distance: 2.1626998011777094
  fitness: 21.626998011777093
  fitness_distance: 21.626998011777093
  fitness_frequency: 10
  generation: 83
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 8311
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7649678008662915, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4481581328235813, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 3.4639862950305886, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.060617539472037, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.7395012823179614, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.7147293575682196, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.7435827673222204, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.093413799407767, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.5332257031905663, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.4181971816329983, enabled: true}
