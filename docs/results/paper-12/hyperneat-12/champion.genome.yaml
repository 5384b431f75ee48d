# checksum 1bdf4576ef101aa4
taugait_genome: 1
method: hyperneat
info:
  distance: 1.10992991068302
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 521
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7414255954015866, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.0649373203122428, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.5790000407756428, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.5129779440916027, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9789630440363586, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.8068414278709114, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.8415387942235659, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.047084053381439, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 2.2437598433303583, enabled: true}
