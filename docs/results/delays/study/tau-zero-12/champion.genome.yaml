# checksum fnv1a64 bd270afc6e19e207
taugait_genome: 1
method: tau-zero
info:
  distance: 0.0020870492669741317
  fitness: 0.11226952566826745
  fitness_distance: 0.4451319780572348
  fitness_frequency: 0.11226952566826745
  generation: 13
  phi_0: 71
  phi_1: 55.4
  phi_2: 70.9
  phi_3: 55.4
  phi_4: 3
genome:
  id: 1378
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.1663541371060864, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.01928837533324479, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.406031192472651, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3306932882082283, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.1714551969948546, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.4104711042840866, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.11232832501533008, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.02030014357387444, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.7319788418836723, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.5704946237063373, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.2173315838881521, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -4.529823284061164, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.0857920760100108, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.6993213297980416, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.37317020386464034, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.4082378190178635, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.30294195444821237, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.6068164552124361, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.377379893407043, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.8624867077879644, enabled: true}
