# checksum fnv1a64 74968cc45e339268
taugait_genome: 1
method: hyperneat
info:
  distance: 0.3597496994895538
  fitness: 2.7775901386654436
  fitness_distance: 2.7775901386654436
  fitness_frequency: 2.9118611604729048
  generation: 67
  phi_0: 2.4
  phi_1: 2.450000000000025
  phi_2: 2.450000000000025
  phi_3: 2.4
  phi_4: 2.4
genome:
  id: 6729
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.4125553393714394, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -2.4007076855561302, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.5980817179836024, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.5848750607687985, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.10891202894349661, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.2301604903731556, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 2.557360760589379, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.358715143523069, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.9722445836907638, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.53702896410002, enabled: true}
