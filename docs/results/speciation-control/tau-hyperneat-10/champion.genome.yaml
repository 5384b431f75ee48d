# checksum 13ea2b11205fc33b
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0131702736624346
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 573
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.159907453967626, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5643372504179516, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9623832089342467, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.21043594126290158, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9335535051257474, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.06771805877717624, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.3227386169770077, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.7645241467566726, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.6472935382185243, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.15584301043787874, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.38680864825528083, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.07922481115274582, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8024669893995385, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.41024725658619654, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.011316359246824281, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.5509180098710003, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.503234802674252, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.8002838241064153, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.5624143132738317, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.42830553191683607, enabled: true}
