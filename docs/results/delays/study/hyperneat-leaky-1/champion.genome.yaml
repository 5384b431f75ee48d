# checksum fnv1a64 6028b0d40a33bd5a
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.3775615110822
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 11
  phi_0: 1.7000000000000344
  phi_1: 1.7000000000000344
  phi_2: 1.7000000000000344
  phi_3: 1.7000000000000344
  phi_4: 1.7000000000000344
genome:
  id: 1194
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.3239501955694993, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.31997583061440515, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.643920306929849, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.3482289188000659, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.3162728197342164, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.5470208733131063, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.2946430364335895, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.1409079894280515, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -2.0377125770136773, enabled: true}
