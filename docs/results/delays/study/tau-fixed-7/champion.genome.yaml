# checksum fnv1a64 8e07e9dc5ab983ba
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.386987858939315
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 20
  phi_0: 1.1000000000000223
  phi_1: 1.1000000000000223
  phi_2: 1.1000000000000223
  phi_3: 1.1000000000000223
  phi_4: 1.1000000000000223
genome:
  id: 2019
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7625021664554743, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 2.3639663222242833, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.30907474595034906, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.1714702237094627, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.2995259999211917, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.5501033366987219, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.4139740129609437, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.5089113933608198, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.2523107751757043, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.11310942717886796, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.25787438030340837, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.4557498263600212, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.3063236777016495, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.5248756354710642, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -2.182537430528558, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.6709326340321746, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.6015706012610627, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.028828556663967997, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.2304738994352153, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.398670246200381, enabled: true}
