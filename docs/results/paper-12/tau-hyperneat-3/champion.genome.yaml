# checksum fbc4261f8cc20f30
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.239510948326887
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3500000000000272
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 307
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6415661419170713, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.18369658035484693, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.7012704835167165, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.6531988727921345, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.5410272407390762, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.3293187512439961, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.031924512807103705, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.16668976763396204, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.06623638488697514, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.639010673876566, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.19909331495913674, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.22397422332862296, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.9992064898795119, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.2639145420200546, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.2925409125870306, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.01880047848225181, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.1627074546863685, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.31418339431369585, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.7206768419667755, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5507652797749156, enabled: true}
