# checksum de6459edfb5b56a5
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.06220464177448
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.2500000000000253
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 504
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.13690358650147966, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.024303714915285712, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.1893073664177582, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.24832858971814117, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9957029887092984, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3087699070990779, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.7608004835220719, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7609371921542466, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.17121062602721265, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.22390945092226594, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.684413552443418, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.8561857467625219, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.46815721029193164, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.8497736971449981, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.11011360787362065, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.35935014058800197, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.5120713002689333, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.5089739935068005, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -1.4905112720954397, enabled: true}
