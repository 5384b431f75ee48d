# checksum b35dbf58938aee21
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0675748920456842
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 383
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7343462214970423, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.21330196171580718, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.4318794803935397, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.19981064138004861, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.213406555963855, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.1435538831487697, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.9902217041216193, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.026462845784725575, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.3781624769457883, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7667921065480408, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.2772984775523112, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.952397521835916, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.3530627071236223, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.7594657342073563, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.38994095676954155, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.14868567189083015, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.2617596134205753, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.36675721218107404, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.3237768729977437, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.6118151962870073, enabled: true}
