# checksum 8ec388065b560d4a
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.115214655748688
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
  id: 358
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.1897815491386834, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.1014984128032705, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.9159216599833393, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.27201792659207025, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.1103513914530696, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.026498042324092363, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.588774482604927, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.17616564968123027, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.8347524834769352, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6428190166425325, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.7293434370091397, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.1518656155562872, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.9850236065032631, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.4914855640781244, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.06925076173372435, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.20949419492651944, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.0849415508872096, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.3660202487809674, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.114949908285964, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.006617000586888855, enabled: true}
