# checksum fnv1a64 5ce0e95e317fb349
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.2111328716354783
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 26
  phi_0: 1.8000000000000365
  phi_1: 1.9000000000000385
  phi_2: 1.9000000000000385
  phi_3: 1.9000000000000385
  phi_4: 1.9000000000000385
genome:
  id: 2692
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.8047683314115104, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.0159416726435766, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 2.2700408031682655, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 2.7507907177919315, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.658281398042144, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.40349255910497583, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.15129421176999752, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.6418346886271593, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.9986629290284377, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 2.1101885076303386, enabled: true}
