# checksum fnv1a64 73439db81476ede9
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.3684130885479011
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 10
  phi_0: 1.3500000000000272
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1031
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7749966862034787, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.131267595835749, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.4070040174052556, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.0502875615417744, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.2805355116567779, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.11180021929613315, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7889882630526959, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.0623649346533615, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.8644853885150265, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6617451491658901, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -1.386946517744826, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.8593590629557836, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.4992069945974063, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.5403284917010958, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.296994035639222, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.8024809273749817, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.728781507588475, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.16532587829162207, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.7615282250047488, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.187714649153535, enabled: true}
