# checksum 3381c19803dee30f
taugait_genome: 1
method: tau-zero
info:
  distance: 0.3218108286474845
  fitness: 2.3756494852078553
  fitness_distance: 2.3756494852078553
  fitness_frequency: 3.498459791303824
  generation: 71
  phi_0: 5.250000000000107
  phi_1: 1.9500000000000395
  phi_2: 2.5000000000000506
  phi_3: 2.3500000000000476
  phi_4: 0
genome:
  id: 7110
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: gaussian}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7356215893801734, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.795718806710163, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 3.3511619838301168, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.600673999958856, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.3190303399121269, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9044244476967991, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.6823208256740527, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6322424245639319, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.6070097822211342, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.2676679363621488, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -1.1945829243203898, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.15449754676723582, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.7241675803125631, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.8311153848547238, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.19413676299124405, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.08179806146359217, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 2.0468282176215666, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.49970545277041345, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.25768601540317554, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5442628270659929, enabled: true}
