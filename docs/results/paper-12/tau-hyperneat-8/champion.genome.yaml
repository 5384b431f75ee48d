# checksum 6a184794a211e1d3
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0552029437558637
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 6
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 687
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7561197441491967, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.4745813465382185, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.1610198679710775, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.5921089036479263, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.8703473668039459, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.05408681697610396, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7760648130468348, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6813091098324305, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.4058398943425532, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.8321487109604562, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.7960294543011688, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.4035145556814731, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.33244707676755764, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.6472602882132295, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.2694723587646966, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.25205556519539507, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.9335391510410506, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.48390749506348185, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.8758101553310798, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -1.2272686443399996, enabled: true}
