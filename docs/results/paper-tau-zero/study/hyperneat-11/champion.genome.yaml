# checksum fnv1a64 2461d5d3cc5a1739
taugait_genome: 1
method: hyperneat
info:
  distance: 1.587182715293335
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
  id: 486
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.39150461198365466, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.03147790443080489, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.190971193847958, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.4129621743466684, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.9653968368409522, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.37774712277746114, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.7882326497771326, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.36619259133046, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 2.152391825979491, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.18866619387230932, enabled: true}
