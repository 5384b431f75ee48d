# checksum 7bcb846890ea309a
taugait_genome: 1
method: hyperneat
info:
  distance: 0.49048958623061034
  fitness: 4.44301144564694
  fitness_distance: 4.44301144564694
  fitness_frequency: 5.0893393628900245
  generation: 68
  phi_0: 1.5000000000000304
  phi_1: 1.5500000000000314
  phi_2: 2.3000000000000465
  phi_3: 4.100000000000083
  phi_4: 0
genome:
  id: 6849
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.9169656639821695, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8497421166738168, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.7601073443281366, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.1238334307419646, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -3.3588200801466384, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 3.6330257973686018, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.16017409996208581, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.36544081372479864, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -2.2512994132422515, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.3949521690374045, enabled: true}
