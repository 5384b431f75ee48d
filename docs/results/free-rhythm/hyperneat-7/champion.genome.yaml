# checksum 26e03e5f0db5c308
taugait_genome: 1
method: hyperneat
info:
  distance: 0.48244712414479723
  fitness: 1.6898265817498626
  fitness_distance: 4.329792124497706
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 203
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.3193850656343289, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.16861428392973782, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.4582968481181626, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.40618019939694094, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.2554597689695902, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9666562771935867, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.6884040126976654, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6226008860183014, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.8893920244736637, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5243898703740884, enabled: true}
