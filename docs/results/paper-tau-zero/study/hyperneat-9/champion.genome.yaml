# checksum fnv1a64 4838d5cda38c3a09
taugait_genome: 1
method: hyperneat
info:
  distance: 1.3519246540176204
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 355
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.05951274461760181, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.4599645304577085, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.5119589875607379, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.44486435303822897, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.760351819108311, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.002186828804681684, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.3452506083917942, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.12132812824368433, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.7891298407499612, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.2510217045950099, enabled: true}
