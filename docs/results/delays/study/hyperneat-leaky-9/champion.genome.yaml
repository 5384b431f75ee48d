# checksum fnv1a64 8a6ba226ba1eff33
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.073388335673497
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 9
  phi_0: 1.7000000000000344
  phi_1: 1.7500000000000355
  phi_2: 1.7000000000000344
  phi_3: 1.7000000000000344
  phi_4: 1.7000000000000344
genome:
  id: 982
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
