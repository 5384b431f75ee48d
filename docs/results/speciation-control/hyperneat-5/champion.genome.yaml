# checksum 013ac909cf3f4051
taugait_genome: 1
method: hyperneat
info:
  distance: 1.1163245665603023
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 6
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 613
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9444017182004931, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6411381390180543, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.25929576161836465, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.00229110789178, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9003158228200847, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.3151951216303817, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.9683092996168918, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.49183872186582145, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.0320398128975303, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5765444092279968, enabled: true}
