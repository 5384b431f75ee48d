# checksum fnv1a64 e725450980c800f7
taugait_genome: 1
method: tau-zero
info:
  distance: 0.8235568871405224
  fitness: 6.990842868317486
  fitness_distance: 9.072946334003216
  fitness_frequency: 6.990842868317486
  generation: 75
  phi_0: 2
  phi_1: 2
  phi_2: 1.9
  phi_3: 2
  phi_4: 2
genome:
  id: 7552
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
