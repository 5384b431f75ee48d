# checksum fnv1a64 49da10897a54fd99
taugait_genome: 1
method: hyperneat
info:
  distance: 1.0462183162420033
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.3000000000000262
  phi_1: 1.3500000000000272
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 454
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7870498339806433, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4980904701632968, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.0751414148236227, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.4582981000291668, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.0250765404844115, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.8135625522024099, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.05233403038330464, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.9334583143358572, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.8733959523153118, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.4462341427302648, enabled: true}
