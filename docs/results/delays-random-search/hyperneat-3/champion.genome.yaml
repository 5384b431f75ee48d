# checksum fnv1a64 d2162807ff709aa8
taugait_genome: 1
method: hyperneat
info:
  distance: 0.06316191037777828
  fitness: 0.6439591888235279
  fitness_distance: 0.6439591888235279
  fitness_frequency: 5.806035045405394
  generation: 47
  phi_0: 2.050000000000021
  phi_1: 2.1000000000000427
  phi_2: 2.050000000000021
  phi_3: 2.050000000000021
  phi_4: 2
genome:
  id: 4793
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
    - {innovation: 0, source: 0, target: 5, weight: 0.4160964373367291, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6795136340845731, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.26939241800551317, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.38141858671337747, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.2813962972049082, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.15345284802453318, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.5479696500477449, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.061188718763706795, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.4424655915704909, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.12995869421368011, enabled: true}
