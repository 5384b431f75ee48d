# checksum 081bfa6aea92d1be
taugait_genome: 1
method: tau-zero
info:
  distance: 0.36212140943125337
  fitness: 1.6898265817498626
  fitness_distance: 2.804027192946841
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 244
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.1897815491386834, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.575035413865312, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.47789050249208853, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.299426713720096, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.7587697485483964, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.3025174800189496, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.5272796675863877, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.12836711552727564, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.36413476461501104, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.14902385245505445, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.952010198992142, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.06166158576077222, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.655133025123126, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.6886916856149681, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.6439253290696885, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.8612577686378644, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.5396479044478351, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.690174165551168, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.552506947924571, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.9740277987992247, enabled: true}
