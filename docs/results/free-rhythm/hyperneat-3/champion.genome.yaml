# checksum 3d0b8c1c4e0f275c
taugait_genome: 1
method: hyperneat
info:
  distance: 0.804353775756466
  fitness: 4.261606666129219
  fitness_distance: 8.872601782715773
  fitness_frequency: 4.261606666129219
  generation: 66
  phi_0: 0
  phi_1: 0
  phi_2: 1.2500000000000253
  phi_3: 2.0000000000000404
  phi_4: 0
genome:
  id: 6652
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 2.47040638892224, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.1059999213213365, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.145284940248891, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.11133427218796, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.5833883672609134, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.03195082413071722, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.4870868938808585, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.019820928340947397, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 2.6527575461583437, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.0296314446108688, enabled: true}
