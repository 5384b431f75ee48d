# checksum fnv1a64 7341ed9f53505269
taugait_genome: 1
method: hyperneat
info:
  distance: 0.4442003121109716
  fitness: 0.1646096561288131
  fitness_distance: 3.808483400150113
  fitness_frequency: 0.1646096561288131
  generation: 84
  phi_0: 3.200000000000065
  phi_1: 4.200000000000033
  phi_2: 4.000000000000032
  phi_3: 3.200000000000065
  phi_4: 3.200000000000065
genome:
  id: 8419
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6634445231680239, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.14291164857305036, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9313772102684034, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.3834341036254465, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.3193548621793627, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.0822451061166607, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.056933002027083957, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6349106144996493, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.37028625402012183, enabled: true}
