# checksum 4dc48b352fdb2ff4
taugait_genome: 1
method: hyperneat
info:
  distance: 1.4908977287695917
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
  id: 387
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.5738643730450526, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.48261088555400156, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.7849141912145041, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.1750745727543976, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.083738429665884, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.2075730418601549, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.6367293855973416, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.1275425936612231, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9692393327004876, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.418073582395841, enabled: true}
