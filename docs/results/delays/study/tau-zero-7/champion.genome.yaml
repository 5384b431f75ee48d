# checksum fnv1a64 798501ced7e0ba68
taugait_genome: 1
method: tau-zero
info:
  distance: 0.06787649186866437
  fitness: 0.6619373337462808
  fitness_distance: 0.6619373337462808
  fitness_frequency: 10
  generation: 9
  phi_0: 0.8
  phi_1: 0.8
  phi_2: 0.8
  phi_3: 0.8
  phi_4: 0.8
genome:
  id: 959
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9655756367911089, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.1554578940011808, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.7323643718857682, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.81000506266693, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.43849189546117184, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.4735494354934171, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.4130442743703886, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7160363053380112, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.4538193894245923, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.20466764626956757, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.07419486117407037, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.32758932390247697, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.15651614562613175, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.2985918452563237, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.9738815943045502, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.3650950925008869, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.7964333027294093, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -1.2993692690032266, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.9548027033746602, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -2.231220081795213, enabled: true}
