# checksum fnv1a64 d9ca9f190101de28
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.0368318705690538
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 28
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.3500000000000152
  phi_3: 1.4000000000000283
  phi_4: 1.4000000000000283
genome:
  id: 2851
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.1809548514784387, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.8714743314628738, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.2547730493823865, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -2.3885259574135684, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.47463519611161, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.048242927319197, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.3782640363564663, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.3775221384872387, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.4752727913178938, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.11012943055646435, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.40570386762368066, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.19724117571742758, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.752267941550148, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.9013626195638382, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 2.548801179789763, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.0925020850123113, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 3.2093687480686683, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.560946790319107, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.6157032314606297, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.12943263234307498, enabled: true}
