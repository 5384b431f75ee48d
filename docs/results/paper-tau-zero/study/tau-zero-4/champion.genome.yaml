# checksum fnv1a64 e486e9f7a3b626dc
taugait_genome: 1
method: tau-zero
info:
  distance: 1.0980791138209973
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 6
  phi_0: 1.3500000000000272
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.4000000000000283
  phi_4: 1.3000000000000262
genome:
  id: 654
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: gaussian}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.4147680901259658, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.3447461652999853, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.050482703916132354, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.5576389796626096, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.08855092017625221, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.053295794806745844, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.9096978528514691, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7365700355659278, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.33344074698861687, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -1.1491368291673867, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.2346817855838963, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.5477357693978975, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.5995965872260796, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.7721318456917334, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.005324287159445329, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.36339673299688435, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.9051008774475311, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.028925777928505425, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5670989357986549, enabled: true}
