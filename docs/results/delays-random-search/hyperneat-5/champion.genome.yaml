# checksum fnv1a64 4ac5dedaed8c2a69
taugait_genome: 1
method: hyperneat
info:
  distance: 0.4100942289362759
  fitness: 0.009012068556838334
  fitness_distance: 3.3706986399949552
  fitness_frequency: 0.009012068556838334
  generation: 74
  phi_0: 4
  phi_1: 4
  phi_2: 4
  phi_3: 4
  phi_4: 3.8
genome:
  id: 7476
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
    - {innovation: 0, source: 0, target: 5, weight: 0.47513905011826396, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.8345697244555483, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.39629161079549724, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3159582678813946, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.7283846254989839, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.12821468187388252, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.8691439470402387, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.5752305036236014, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.2858308428819465, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.19649991498001018, enabled: true}
