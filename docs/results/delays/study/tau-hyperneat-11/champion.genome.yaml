# checksum fnv1a64 aa6a52a637bbedb3
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0958244197276734
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 19
  phi_0: 1.4
  phi_1: 1.4
  phi_2: 1.350000000000013
  phi_3: 1.4
  phi_4: 1.5000000000000304
genome:
  id: 1907
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 2.102641956864029, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.3012287378730407, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.7832514352681985, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.11192952206804241, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.6161554803050457, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.30737431242277646, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.7847011135386546, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.2173321622934528, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.2412444870108075, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 2.387530081097233, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.2025723815562792, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 1.2976958791649873, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.7976497455057978, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.0934311893862785, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.086535164816163, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.2341284788832008, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.1327452367176708, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.06912956359471592, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.2322305931179334, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 3.1918044406011834, enabled: true}
