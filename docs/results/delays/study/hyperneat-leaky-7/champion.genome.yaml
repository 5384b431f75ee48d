# checksum fnv1a64 913edffa8ce875b5
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.0986743298950243
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 1
  phi_0: 1.8500000000000374
  phi_1: 1.8000000000000365
  phi_2: 1.9000000000000385
  phi_3: 1.9000000000000385
  phi_4: 1.9000000000000385
genome:
  id: 112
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
    - {innovation: 0, source: 0, target: 5, weight: 0.8877038049871284, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.1338899076829021, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.1637780558236379, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.5487061991490052, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9537685083021894, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.7824408118878028, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -2.090183239324322, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.5431207901170816, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.2907399645127664, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.11911416286794418, enabled: true}
