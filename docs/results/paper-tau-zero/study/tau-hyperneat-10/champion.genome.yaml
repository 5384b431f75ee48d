# checksum fnv1a64 d8c1c0e8a57fc836
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.3391232159250326
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 2
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 295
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
    - {innovation: 0, source: 0, target: 5, weight: -0.4208138500745642, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.25313945333688637, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.8986692673497296, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.3480296052568682, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.5115355104113213, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3045914855170131, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5897269452873901, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.9373755868045746, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.015872332834976688, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.44889918633705583, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.2976439661599468, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.48311435505136147, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.5670902458938152, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.8526994052800432, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.4996945930405473, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.7077678136492588, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.371300242308954, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.3047064447301684, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.8962577375330993, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.5230805472821626, enabled: true}
