# checksum fnv1a64 94724b5fd0b993c0
taugait_genome: 1
method: hyperneat
info:
  distance: 0.13304154716598343
  fitness: 0.27145863207889986
  fitness_distance: 0.954833877690714
  fitness_frequency: 0.27145863207889986
  generation: 6
  phi_0: 3.2
  phi_1: 3.2
  phi_2: 3.2
  phi_3: 3.2
  phi_4: 3.2
genome:
  id: 647
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7363483162750067, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.5766705065284063, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.9647894508739445, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.7637568245350879, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.8402772818233578, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.48144733545262475, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.9905236535573287, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.5816947534292896, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5568900448741166, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.6196974131764676, enabled: true}
