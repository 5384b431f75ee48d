# checksum a171c2133c441a46
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.6871242486576932
  fitness: 16.871242486576932
  fitness_distance: 16.871242486576932
  fitness_frequency: 10
  generation: 17
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1765
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7375812771271243, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.0124996867893894, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.7664605772730324, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.9413297609762068, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 2.018224377115987, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.4735019129822935, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7961353691624864, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.22097285500537323, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.16201707809666477, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.1613896528523655, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.4080653390154063, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.7131956797797682, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.6189760789123158, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.04980058772440488, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.297991673379486, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.9670964407975122, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.6576682481267886, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.2935185099623803, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.8565261927867965, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.7668418670323226, enabled: true}
