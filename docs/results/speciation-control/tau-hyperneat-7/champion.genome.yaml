# checksum 95507e52c4b23ec2
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0680438102095284
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 7
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 727
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.08424472066138389, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.5222107039429965, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.005491550830568098, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.4991954347257956, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.004473074424515, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9666562771935867, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5423912239037145, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.5893709755433956, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.25679808865928694, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.898934648382737, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.41849975643598003, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 1.074901266289424, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.058590823674679327, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.0926369197598582, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.4825277715802072, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.03112014049490197, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.8442898447984393, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.3076922669550959, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.7330850218702023, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.13256812247077698, enabled: true}
