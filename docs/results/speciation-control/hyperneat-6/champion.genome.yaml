# checksum 17b58f822d418add
taugait_genome: 1
method: hyperneat
info:
  distance: 1.1807185521571217
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3500000000000272
  phi_1: 1.3500000000000272
  phi_2: 1.3000000000000262
  phi_3: 1.4000000000000283
  phi_4: 1.3000000000000262
genome:
  id: 338
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.10067071026508109, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.1226071462034046, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.7304704372043705, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.02591680605015667, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.28040696854880953, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.6249250117490059, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.6488653997818756, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.7994063917561465, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.31252938002786845, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.15846598828985672, enabled: true}
