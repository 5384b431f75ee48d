# checksum fnv1a64 b2191f375f69ecca
taugait_genome: 1
method: tau-zero
info:
  distance: 1.0128370299059135
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.2500000000000253
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 431
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.2355505754361853, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.5365439441565147, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.592859426695902, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.8800518872469746, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.2165397148782524, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.4967805230519917, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.218712934008646, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6978845763633381, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.7022242985191711, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7743278425158215, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.39051313874697335, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.49961496873653743, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.0438589156679907, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.7448830249910341, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.41886713811221865, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.33253592099003493, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.7194469894686114, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.3147761127722533, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.9663209413044969, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.7704940736641765, enabled: true}
