# checksum 64faefa691407cf8
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.7872674896296263
  fitness: 17.872674896296264
  fitness_distance: 17.872674896296264
  fitness_frequency: 10
  generation: 57
  phi_0: 1.3000000000000262
  phi_1: 1.3500000000000272
  phi_2: 1.3500000000000272
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 5776
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
    - {id: 10, kind: hidden, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.6027908151648906, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.1483949847751829, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.16382728262749946, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.2637114693539868, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.07832063802664363, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.07111417469345113, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.4751920176957488, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.2500369418101613, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9192343218099728, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.24811014840973228, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.5895876200018179, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.9627331808155706, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.5105165378308276, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.7480149146242532, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.3476186626461173, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.6997342615295687, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 2.5080157522871027, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.21081215028222577, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.7369532599851316, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.6564780831169974, enabled: true}
    - {innovation: 22, source: 1, target: 10, weight: 1.7786707297365902, enabled: true}
    - {innovation: 23, source: 10, target: 6, weight: -1.7137979371166552, enabled: true}
