# checksum fnv1a64 0724e1a6d48f0a8e
taugait_genome: 1
method: hyperneat
info:
  distance: 0.26958939451235503
  fitness: 0.01122446166626749
  fitness_distance: 1.8877746067740842
  fitness_frequency: 0.01122446166626749
  generation: 23
  phi_0: 3.900000000000079
  phi_1: 3.900000000000079
  phi_2: 3.900000000000079
  phi_3: 3.900000000000079
  phi_4: 3.900000000000079
genome:
  id: 2385
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4784125905529989, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
