# checksum fnv1a64 71402350ea6509db
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0686153070554472
  fitness: 9.247710717079302
  fitness_distance: 10
  fitness_frequency: 9.247710717079302
  generation: 90
  phi_0: 1.9500000000000395
  phi_1: 1.9000000000000385
  phi_2: 1.9000000000000385
  phi_3: 1.9500000000000395
  phi_4: 2.0000000000000404
genome:
  id: 9007
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.08878179707064149, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5950329143294892, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.015725406146568144, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3671768071461481, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.23089589756980589, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.9109567625766366, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.3727968438160525, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.7720343229693782, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.6874380357942136, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5640866107470885, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.12763313017314948, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.472527375807698, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.11545715343743179, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.8318018766503954, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.6457062238862639, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.44889945189583713, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.5651446715729724, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.2894385092302598, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.3203902059038686, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.6982095088042661, enabled: true}
