# checksum fnv1a64 58e7c7ed7fca10e9
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.1523812094527506
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 22
  phi_0: 1.2500000000000253
  phi_1: 1.2
  phi_2: 1.2
  phi_3: 1.4000000000000283
  phi_4: 1.2000000000000244
genome:
  id: 2266
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.867452971736101, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.4778550641344999, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.11048448684983081, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.9281946438881252, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.0045417101837981, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3009416893825097, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.9910873064432623, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.9244525133093381, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9458200745221106, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.9742102524838085, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.6596329956501241, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.1315402165130124, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.16246785094525262, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.2254258886520544, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.9374041071742837, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.7449186352217344, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.4210734234593956, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.9942540891925478, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 2.180345197838875, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.4583132595230033, enabled: true}
