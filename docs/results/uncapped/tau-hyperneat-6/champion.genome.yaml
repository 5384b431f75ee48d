# checksum d89aa4cd2097507d
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 2.5600830090678235
  fitness: 25.600830090678237
  fitness_distance: 25.600830090678237
  fitness_frequency: 10
  generation: 61
  phi_0: 1.3000000000000262
  phi_1: 1.9500000000000393
  phi_2: 1.9500000000000393
  phi_3: 1.3000000000000262
  phi_4: 1.2000000000000244
genome:
  id: 6111
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
