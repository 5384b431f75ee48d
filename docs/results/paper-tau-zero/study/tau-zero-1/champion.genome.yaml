# checksum fnv1a64 55694cb9dd45a0be
taugait_genome: 1
method: tau-zero
info:
  distance: 1.3313822375781672
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.2500000000000253
  phi_3: 1.3000000000000265
  phi_4: 1.3000000000000262
genome:
  id: 321
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.42791636929363785, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.092390819215583, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.08375089755679532, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.2572701340961961, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.356481796124831, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.5645760365245742, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.059834799711482714, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.091460583498594, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.913682659546535, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7294479199165835, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.8680723967208613, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.21495213815883063, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.20649690288185307, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.00045104738979429015, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6703536769055247, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.19398150076821907, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.4119859445581726, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.24088340847325268, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.9231236986436744, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.20957728604194004, enabled: true}
