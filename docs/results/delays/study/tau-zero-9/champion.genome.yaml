# checksum fnv1a64 3159473202395ad7
taugait_genome: 1
method: tau-zero
info:
  distance: 0.14500658254637505
  fitness: 1.0183331697741278
  fitness_distance: 1.0183331697741278
  fitness_frequency: 10
  generation: 18
  phi_0: 1.6
  phi_1: 1.6
  phi_2: 1.6
  phi_3: 1.6
  phi_4: 1.6
genome:
  id: 1817
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.04807031227271996, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5031229565479071, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.010332833432384225, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.7068248109681907, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.27310333869664316, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.4181779486317705, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -2.181991770140515, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9271898897455713, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6174467113058508, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.2838828600621005, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.24216249442267046, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.7323297108890086, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.10356862891919372, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.1552834893513919, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.7489665175807103, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.34030393664458947, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.4152812782987363, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.1652850688062799, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.04171837136887957, enabled: true}
