# checksum e34617e220c74841
taugait_genome: 1
method: hyperneat
info:
  distance: 1.8619825506507237
  fitness: 18.619825506507237
  fitness_distance: 18.619825506507237
  fitness_frequency: 10
  generation: 42
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 4251
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.756615281473282, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5245501693519912, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.01415241827279922, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.8638502921895073, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.11992430219052663, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.7536765492897723, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.11620257124636002, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.11009633279083397, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.47915972085213954, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.9407415853707601, enabled: true}
