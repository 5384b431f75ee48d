# checksum fnv1a64 51e7683e5ab429b7
taugait_genome: 1
method: hyperneat
info:
  distance: 0.4148240646936525
  fitness: 0.27145863207889986
  fitness_distance: 3.429754237723607
  fitness_frequency: 0.27145863207889986
  generation: 70
  phi_0: 3.2
  phi_1: 3.2
  phi_2: 3.2
  phi_3: 3.2
  phi_4: 3.2
genome:
  id: 7029
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.9280074132957885, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.46467045149236585, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -2.849280907712611, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.692002469738475, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.16763152654419644, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.6312853185235238, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5557805180558005, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.3460701651004303, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.2961387424933795, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.27245875174399303, enabled: true}
