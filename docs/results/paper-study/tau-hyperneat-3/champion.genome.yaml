taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0502538314412668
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
  id: 447
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.9608585139690946, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.6962090644474316, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.15539092686587314, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.912191449702759, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.561771661362904, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9718345419619632, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.515852631192004, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.1340068051166703, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.4079645002907516, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.5516191410418825, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.7376733410099574, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.34705597088054063, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.3324640359532318, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.6070713588212053, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.1965461411013603, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.4203282857246582, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.9310015400784128, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.35781180188062645, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.21188867824666002, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.7468041908382228, enabled: true}
