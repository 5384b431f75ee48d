# checksum fnv1a64 73d3cff26592ebc7
taugait_genome: 1
method: tau-zero
info:
  distance: 1.678389087815366
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.4000000000000283
  phi_3: 1.4000000000000283
  phi_4: 1.4000000000000283
genome:
  id: 430
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7751600468077323, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5089830078278457, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.037877784073432785, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.1437449099051562, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.09486773346343946, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.7788217172418739, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.20959788169772398, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.46691888120408787, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.6674310257170875, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.91067192452686, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.7613707167502779, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.23020630179677123, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.2598403460176426, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.8031270254133193, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.7926322001084317, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.3764902420981628, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.8101744966553608, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.5338732451435095, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.20868546184100667, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.7692205565697856, enabled: true}
