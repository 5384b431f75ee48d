# checksum fnv1a64 5b922621e6bc93b2
taugait_genome: 1
method: hyperneat
info:
  distance: 0.094824613730474
  fitness: 0.0005071590542554117
  fitness_distance: 0.7727032819138886
  fitness_frequency: 0.0005071590542554117
  generation: 73
  phi_0: 4.500000000000046
  phi_1: 4.4
  phi_2: 4.4
  phi_3: 4.500000000000046
  phi_4: 4.4
genome:
  id: 7374
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.3811732149621486, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -2.562129512611218, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.09274240955996899, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.8549018079515931, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 2.9279298200647004, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.1911519163111568, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.9402635514053654, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.041265197621634324, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.17744168086271772, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.008440115521557656, enabled: true}
