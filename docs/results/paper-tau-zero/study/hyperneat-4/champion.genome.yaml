# checksum fnv1a64 a961141432964821
taugait_genome: 1
method: hyperneat
info:
  distance: 1.2944144168209286
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 2
  phi_0: 1.2000000000000244
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.2000000000000244
genome:
  id: 270
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.05185903155576965, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.1984728790716013, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.47867079891825615, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.11146429138599022, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.8158926752874283, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.6546373566970092, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.7490945635972295, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.09569883096438758, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.8044944701128085, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.29811270093073294, enabled: true}
