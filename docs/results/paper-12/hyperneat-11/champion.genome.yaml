# checksum d3f289ec2c242526
taugait_genome: 1
method: hyperneat
info:
  distance: 1.3440618631017547
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.3000000000000262
  phi_1: 1.4000000000000283
  phi_2: 1.3500000000000272
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 476
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6091705811020682, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.986517187996234, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.2560761842902798, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.5449236630861648, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.4331170815057637, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.6327189786208999, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.373910189717351, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.2207412841388338, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.7359355724508885, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.32197326556800876, enabled: true}
