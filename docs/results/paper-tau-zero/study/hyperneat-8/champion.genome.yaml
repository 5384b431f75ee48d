# checksum fnv1a64 3862b949a2ad1768
taugait_genome: 1
method: hyperneat
info:
  distance: 1.0847654250107392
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
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.5155414545628783, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.009808637943521437, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.1016384220679124, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.8788373738018214, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.851510591790235, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.6179105740644095, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.27599831724619783, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7478075604846486, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.26386186132362854, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7453592538727261, enabled: true}
