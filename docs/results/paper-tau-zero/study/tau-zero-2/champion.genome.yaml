# checksum fnv1a64 9da002d81b097966
taugait_genome: 1
method: tau-zero
info:
  distance: 1.3537908283416706
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.2500000000000253
  phi_3: 1.4000000000000283
  phi_4: 1.3000000000000262
genome:
  id: 510
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: gaussian}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.8072080523879885, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.90090095088797, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.566069669073225, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.2491300547120745, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.05447998324143366, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.219719483035049, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.4822526796328501, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.5327215845262518, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.9156251295949625, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.011894076346491533, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.02554574078522187, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 1.405409983893847, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.6066628088271169, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.7344433119447558, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -1.6618985883646342, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.17952675483484037, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.2401837535324128, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.06687760427638986, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.2389712956925874, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.9481048057416066, enabled: true}
