# checksum fnv1a64 23fbf15a14f93ee2
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.199646158484689
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 18
  phi_0: 1.8000000000000365
  phi_1: 1.8000000000000365
  phi_2: 1.9000000000000385
  phi_3: 1.9000000000000385
  phi_4: 1.9000000000000385
genome:
  id: 1879
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.05705772161228395, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.2820656603601203, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -2.1136462128130615, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.3462336647621744, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.6976063032714553, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7260799905230972, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 2.3533838319853926, enabled: true}
