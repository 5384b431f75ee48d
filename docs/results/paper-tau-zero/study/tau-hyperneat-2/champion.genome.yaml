# checksum fnv1a64 9f6064ccfc1c81de
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1868031780432722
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
  id: 507
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.8771771726199744, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.29086178142820107, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.44247082439485486, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.3714692662284266, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.08220416591684554, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.6652555516383676, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.880735063769837, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.2277537044150919, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.056837585554913916, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.0919724041549595, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.4154660064778316, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.18435591325977047, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.6435407974818539, enabled: true}
