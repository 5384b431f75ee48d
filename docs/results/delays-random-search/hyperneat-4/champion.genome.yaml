# checksum fnv1a64 c0fd4463330bed3c
taugait_genome: 1
method: hyperneat
info:
  distance: 0.25883265531230154
  fitness: 4.0480101659186045e-09
  fitness_distance: 1.7966644552284317
  fitness_frequency: 4.0480101659186045e-09
  generation: 27
  phi_0: 5.900000000000119
  phi_1: 5.900000000000119
  phi_2: 5.900000000000119
  phi_3: 6.90000000000014
  phi_4: 5.900000000000119
genome:
  id: 2719
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7263050822445654, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.3070134627022745, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.24650064098870605, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.536309724526062, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.05571081931054156, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.8227000220907588, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.49782946230159353, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.8168873721563288, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.819660535145688, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.8588255601818207, enabled: true}
