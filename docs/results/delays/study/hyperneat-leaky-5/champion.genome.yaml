# checksum fnv1a64 079ab7a1a477f47a
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.043715994843259
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 24
  phi_0: 0.9500000000000112
  phi_1: 0.9500000000000112
  phi_2: 1.0000000000000202
  phi_3: 1.0000000000000202
  phi_4: 1.0000000000000202
genome:
  id: 2432
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.3425926834063384, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.0859543312101287, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.1264058104196497, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.7612261543638472, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.45824250299499764, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.8066181085098523, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.1513909699824536, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.49284960038827785, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.23032263549756793, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -2.178888812015898, enabled: true}
