# checksum fnv1a64 9b1c55b247910b95
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0201928079233695
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 13
  phi_0: 1.6000000000000325
  phi_1: 1.6000000000000325
  phi_2: 1.6000000000000325
  phi_3: 1.6000000000000325
  phi_4: 1.6000000000000325
genome:
  id: 1364
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.3101545376398219, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.4902503610673096, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.19098494302737717, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.687335894554549, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.5156667452650782, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.5544858997122383, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 2.0392498550359934, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6424411785310125, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.6695210814891712, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 3.3183872641823453, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.0983590967015294, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.6582218145938645, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -1.1056316489158158, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.1652312935898808, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.0002051663499059, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.4253955481759313, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.9577854339831766, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -1.1088670935815517, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.357864312647088, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.4862567430102704, enabled: true}
