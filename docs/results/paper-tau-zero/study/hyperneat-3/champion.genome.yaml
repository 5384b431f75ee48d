# checksum fnv1a64 c50d747894486f5f
taugait_genome: 1
method: hyperneat
info:
  distance: 1.0144147195541715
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
  id: 412
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.18028364704825606, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.18369658035484693, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.30239514452448635, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.1707599758684885, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.1392856469096326, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.06420546193583898, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.8127029405073376, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.728832675387949, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.034080745999908624, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.056188882211349434, enabled: true}
