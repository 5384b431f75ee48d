# checksum b6ca0379631f45a8
taugait_genome: 1
method: hyperneat
info:
  distance: 1.8251333040194884
  fitness: 18.251333040194883
  fitness_distance: 18.251333040194883
  fitness_frequency: 10
  generation: 28
  phi_0: 1.2500000000000253
  phi_1: 1.2500000000000253
  phi_2: 1.2500000000000253
  phi_3: 1.2500000000000253
  phi_4: 1.3000000000000262
genome:
  id: 2843
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.86727070816052, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.4147102373930146, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.30603245716003713, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.7284364339456599, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 2.576716588160708, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.04250279148044761, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7731250197019923, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.20412106732739832, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.9121738179652956, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.749327247727645, enabled: true}
