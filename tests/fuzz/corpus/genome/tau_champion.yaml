taugait_genome: 1
method: tau-hyperneat
info:
  distance: 0.14459639030481614
  fitness: 1.0161029468068092
  fitness_distance: 1.0161029468068092
  fitness_frequency: 10
  generation: 0
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.42791636929363785, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4979815630099844, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.08375089755679532, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.3876266465250868, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.356481796124831, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.7736518371737089, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7612936142652884, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.8617620960909478, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.3895218299826919, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.2955934503594948, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.5804110618384508, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.21495213815883063, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.059874619476942614, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.20325897566935236, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6192857820008815, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.19398150076821907, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.7768406249114181, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.25878909945987494, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.9231236986436744, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.43347023864154277, enabled: true}
