# checksum 46066bcc3a4e584f
taugait_genome: 1
method: hyperneat
info:
  distance: 2.3583224123292568
  fitness: 23.583224123292567
  fitness_distance: 23.583224123292567
  fitness_frequency: 10
  generation: 72
  phi_0: 1.3000000000000262
  phi_1: 1.2500000000000253
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 7275
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.461066292413106, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.45920644452404186, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 3.060386522835741, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
