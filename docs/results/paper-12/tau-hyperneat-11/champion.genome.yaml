# checksum 7bd4560ff80395c1
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1805078108031157
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 404
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9885900812370298, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.14117630345067494, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.8665641757232858, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.126190676957686, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.022112771272896792, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.5910948196644505, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.8273008829134854, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.8841444547326074, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.5547978540602458, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.4177252982300361, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.189794252519625, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.8017792012848327, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8592584232652793, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.3124322755370539, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.35528561886255516, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.3855346536188, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.5323021739010907, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.5545716967961557, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.2910401499339603, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.905534548800385, enabled: true}
