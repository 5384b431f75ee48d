# checksum fnv1a64 937213a1f6583393
taugait_genome: 1
method: hyperneat
info:
  distance: 0.3488836423322316
  fitness: 2.6584240782091073
  fitness_distance: 2.6584240782091073
  fitness_frequency: 3.0415918442928525
  generation: 46
  phi_0: 2.4000000000000488
  phi_1: 2.4000000000000488
  phi_2: 2.4000000000000488
  phi_3: 2.4000000000000488
  phi_4: 2.4000000000000488
genome:
  id: 4694
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.5802085026290849, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.3324160514349812, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.7149871113177515, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.7438226306534925, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.0668676829600503, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.2768070896739272, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.26279540512278454, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.5778417206527033, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.9152518156471436, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6867954943752088, enabled: true}
