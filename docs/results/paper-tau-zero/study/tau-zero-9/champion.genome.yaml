# checksum fnv1a64 0434d710466a2d09
taugait_genome: 1
method: tau-zero
info:
  distance: 1.080025933850507
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 2
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.4000000000000283
  phi_4: 1.3000000000000262
genome:
  id: 293
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.4232872995923205, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.2640396883822755, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.3827729501075978, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.8976292359862408, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.4974358313840606, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.654856654513353, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.2780399869193222, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.8860961623152259, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.3130072455112727, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6826247281527378, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.012036014738309841, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.40507441426801405, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.4403512716793248, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.6177340096854465, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.7738426821524678, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.9721743758441967, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.8499622691167497, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.9882995973432109, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.6141978296607331, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.6403315948298829, enabled: true}
