# checksum fnv1a64 c13172e6c6f17dda
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0352892547614116
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 12
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1221
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.32165349625357825, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.8583091433433758, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.9574863606353081, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.5032367419280916, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.6114797596234081, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.043725480788239, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.2949327209601323, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -2.067894721416036, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.03788251829947192, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.1110758358897899, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.08470025168121453, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.17794401944799484, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.330676455139469, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.44648387255774213, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.8058136332788438, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.11211366467886934, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.11089998539505197, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.8025833310942322, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.3882041228850037, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -2.2993059058768432, enabled: true}
