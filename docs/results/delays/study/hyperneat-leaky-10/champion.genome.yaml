# checksum fnv1a64 204d2e77252540f8
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.2997051101755177
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 13
  phi_0: 1.2000000000000244
  phi_1: 1.2000000000000244
  phi_2: 1.2000000000000244
  phi_3: 1.3000000000000262
  phi_4: 1.2000000000000244
genome:
  id: 1397
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.8007854392670916, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.03327521992851157, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9198064776940372, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.41782117212664743, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.2763101265941177, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.08189786907414803, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.3275473745904218, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.3218274457778627, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5457063801274121, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.9996542860625119, enabled: true}
