# checksum fnv1a64 4aacb65f87b08eb6
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0082664651101976
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 13
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.2666666666666924
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
  phi_5: 1.3000000000000262
genome:
  id: 1345
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.8917728190730088, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8115399265656003, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.00501858299750732, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.9721853813763446, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.2663260639545174, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.6109319872007004, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.5706537786312966, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.26742583364687583, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.017728724769294, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.9876731523032027, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.4089351918216435, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.8109054889877669, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8976519403623355, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.5663284383164047, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.4636699407076581, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.0014300506249959669, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.5685580142960989, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.03458994949087557, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.29742070335819315, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.09769223289581519, enabled: true}
