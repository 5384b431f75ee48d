# checksum fnv1a64 9fe70f751f57d9df
taugait_genome: 1
method: hyperneat
info:
  distance: 1.037402915603797
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 1
  phi_0: 1.3500000000000272
  phi_1: 1.3500000000000272
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 176
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7627683379937562, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.5019890758877825, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.3420083151119988, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.2187171429902508, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.4941926716511882, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.5449167417610489, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5825038562905132, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.35266795962169173, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.9558245226593578, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.16838346391740933, enabled: true}
