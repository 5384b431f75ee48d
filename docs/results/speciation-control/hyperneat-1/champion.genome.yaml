# checksum b42e65ccf7411151
taugait_genome: 1
method: hyperneat
info:
  distance: 1.2243181896428945
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.3500000000000272
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 317
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.272618746139762, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.02556935078904, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.0082134764681616, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.44325988241058073, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.8225251261414397, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.32573872838540546, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5481616347895009, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.2502301106244567, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.45561716691866455, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.1163313914839143, enabled: true}
