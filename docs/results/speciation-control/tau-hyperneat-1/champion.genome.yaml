# checksum 9ddc90935254e997
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0686370519890944
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 2
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 262
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.25481116597574016, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.592125962822774, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.31609452369219754, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.36269475092707726, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.1364264561815469, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.37901356517197304, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.4613760948154201, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.7333047777808005, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.13969429740419326, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.27046243662747216, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -1.0121293688582984, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.6527548747447829, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.5793039390129671, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.5567326520132074, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.16266294128208614, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.5004441531665811, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.3139438799441179, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.41220405655780534, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.05081238862887316, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.5173001088819764, enabled: true}
