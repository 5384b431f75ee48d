# checksum fnv1a64 19c0401ba6ba3c40
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.478842873368496
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 13
  phi_0: 1.9000000000000385
  phi_1: 1.9000000000000385
  phi_2: 1.9000000000000385
  phi_3: 1.9000000000000385
  phi_4: 1.9000000000000385
genome:
  id: 1397
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
