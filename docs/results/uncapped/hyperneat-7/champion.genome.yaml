# checksum 460b6203112dec1c
taugait_genome: 1
method: hyperneat
info:
  distance: 1.6815524261948007
  fitness: 16.815524261948006
  fitness_distance: 16.815524261948006
  fitness_frequency: 10
  generation: 76
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 7627
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.4916586255803752, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6132587363953395, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.016047296093129, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -3.285338407929962, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.0212198583432066, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.982185366111989, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -2.6575453198006924, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.0702926930509582, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 3.5751647855553075, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.5178355704828596, enabled: true}
