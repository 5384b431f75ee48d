# checksum c2adad1b2d8b9c77
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.260585672219001
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3500000000000272
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 364
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.9505179127841284, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.4140905011893832, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.4423330143294475, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.2911587683012993, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.0841306268922217, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.07135994348314995, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.38520738115715303, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.14495672399000292, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.13976505968423725, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.43799975612248, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.5348444617991381, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.3651595359940567, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.17154586084360804, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.5596340443068668, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.23404342400842104, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.349742825605563, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.45439233464645806, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.2720169447932437, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.5089739935068005, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.19725879635232202, enabled: true}
