# checksum fnv1a64 04ce4832569a8d65
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0137195769512044
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 27
  phi_0: 1.2
  phi_1: 1.2999999999999998
  phi_2: 1.2999999999999998
  phi_3: 1.2
  phi_4: 1.2
genome:
  id: 2784
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.20498806184537433, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.2028657694955221, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9742097215820164, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.5420688940071895, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.7001385049091096, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.954251898579069, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.9990428994058116, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.2782208883071215, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.44448446994185853, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7252935007919051, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.39579386515689785, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.46020125099909276, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.23046653812832746, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.8496398389003443, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.401186851498029, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -2.8792252467419237, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.5888349339945007, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.7244103220656832, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.1312807096154032, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 2.1038028160942686, enabled: true}
