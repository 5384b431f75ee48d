# checksum 40a09b312bc938ed
taugait_genome: 1
method: tau-zero
info:
  distance: 0.2921155395890759
  fitness: 1.6898265817498626
  fitness_distance: 2.08891817836447
  fitness_frequency: 1.6898265817498626
  generation: 1
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 156
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.8442211003520548, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4885288148834405, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.6000766561293673, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.9308293923506301, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.5170305952954151, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.4465446707383325, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.4252878383010308, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.9528647969331969, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.7390358164415065, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.3601288709062853, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.6781311959102074, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.9762728112348242, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.4889798083482786, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.8880728359953483, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.49506119075593824, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.43484894634196064, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.28581616458371206, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.903576484521186, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.7151113314970459, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.12364405382393051, enabled: true}
