# checksum fnv1a64 696eb2e36575507a
taugait_genome: 1
method: hyperneat
info:
  distance: 0.4937972953224669
  fitness: 4.489904405745352
  fitness_distance: 4.489904405745352
  fitness_frequency: 6.238553585396507
  generation: 62
  phi_0: 2.0000000000000404
  phi_1: 2.0000000000000404
  phi_2: 2.0000000000000404
  phi_3: 2.0000000000000404
  phi_4: 2.0000000000000404
genome:
  id: 6294
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.04356573804976421, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
