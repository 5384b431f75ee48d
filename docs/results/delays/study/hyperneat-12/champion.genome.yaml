# checksum fnv1a64 5c776bfe59337d56
taugait_genome: 1
method: hyperneat
info:
  distance: 0.2642912031180345
  fitness: 1.8425018742987715
  fitness_distance: 1.8425018742987715
  fitness_frequency: 1.879016230625392
  generation: 14
  phi_0: 2.6000000000000525
  phi_1: 2.6000000000000525
  phi_2: 2.6000000000000525
  phi_3: 2.6000000000000525
  phi_4: 2.6000000000000525
genome:
  id: 1473
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.037857620086808, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.9831996269400574, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.08772429560163933, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.2721873821160275, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.9186216522034726, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.4243363980270576, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.983954321232996, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.8324524390749246, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9961657056075892, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5611371433701203, enabled: true}
