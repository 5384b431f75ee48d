# checksum fnv1a64 5ef4c992bca04e69
taugait_genome: 1
method: tau-zero
info:
  distance: 1.2467548519791085
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 78
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 7878
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
