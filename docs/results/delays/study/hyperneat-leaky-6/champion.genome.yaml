# checksum fnv1a64 3f14e4be18a687c8
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.0298068935749247
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 17
  phi_0: 1.8000000000000365
  phi_1: 1.8000000000000365
  phi_2: 1.7000000000000344
  phi_3: 1.7000000000000344
  phi_4: 1.6
genome:
  id: 1742
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.20101265313598116, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.1902487096413263, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.7528617950201233, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.7246694395234736, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.2982778474804557, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.512473807082782, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.4835912610625317, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.47826289564312674, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.06120984336425955, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.13342744785252858, enabled: true}
