# checksum fnv1a64 3791c94fa863660d
taugait_genome: 1
method: hyperneat
info:
  distance: 1.3323970495615134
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
  id: 463
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.24589007609430513, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8752827974842483, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.7985376354108391, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.1886056630762787, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.4542253348036893, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.8149315367837393, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.8938643790967893, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.9013215623292667, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.4132438022415901, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7748624668775432, enabled: true}
