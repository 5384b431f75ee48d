# checksum 1de3c72c8b38b5b4
taugait_genome: 1
method: hyperneat
info:
  distance: 1.2335938048042896
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.3500000000000272
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 512
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.9906908328999202, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6653119457902572, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.06667199891234166, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3982820024606255, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.6629555974498382, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.44539498812584133, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.12813019285684302, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6414224212192776, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.6383964324609978, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7722562729603172, enabled: true}
