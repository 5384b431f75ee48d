# checksum fnv1a64 e05ad3f2d83b7220
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.192356115623952
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 8
  phi_0: 1.3000000000000262
  phi_1: 1.8500000000000374
  phi_2: 1.2500000000000253
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 837
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
