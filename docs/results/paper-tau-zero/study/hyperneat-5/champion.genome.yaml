# checksum fnv1a64 3c68b7c1797527bc
taugait_genome: 1
method: hyperneat
info:
  distance: 1.2697305362206106
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.4000000000000283
  phi_1: 1.3500000000000272
  phi_2: 1.4000000000000283
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 336
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.2043144443074718, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.7041704463238132, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.325379509463586, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.366178526508979, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.6324293501899192, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.4341069137393745, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.7061007825513218, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.5517229614835326, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9338195931492708, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.05496633450123592, enabled: true}
