# checksum 529175a89d7794cf
taugait_genome: 1
method: tau-zero
info:
  distance: 0.2935827063564675
  fitness: 1.6898265817498626
  fitness_distance: 2.10250762737564
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 251
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7119798143170579, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.18983321877255288, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.26295862162774886, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.49471543413567365, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.08263094676317051, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9007459256367669, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.32733525932030516, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.4271454852587976, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.5621741777915432, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.9811142078004935, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.6171448025897794, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.43191818984548536, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.6908780057793871, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.342145296312668, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.5281989925987285, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.687740435368817, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.4618402549059857, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.616751688612842, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.48617881286831, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.671306007293808, enabled: true}
