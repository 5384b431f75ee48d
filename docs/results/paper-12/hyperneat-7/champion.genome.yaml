# checksum f17a29faeae6e94e
taugait_genome: 1
method: hyperneat
info:
  distance: 1.258053604763857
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
  id: 428
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6473787820276038, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.791606963827831, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.5856183203687749, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.4808895195213585, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.15906749495984193, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.26553158984365766, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.7409299516443364, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.44063672285092625, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5478076877700753, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.1036829069743106, enabled: true}
