# checksum fnv1a64 be5f2fc186bfe853
taugait_genome: 1
method: tau-zero
info:
  distance: 1.3095349289537253
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 318
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.45549978664454727, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.11648892758640583, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.02344116812096586, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.550467692567751, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.8836457049589579, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.608335278971674, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.37448177024928353, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.262086824409489, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.24465603029897842, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.36533242745026984, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.11132362994651457, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.13819322444789006, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.1635697225690771, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.3847148720792481, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.34037507194934113, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.017501372883495125, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.9622692124523813, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.7964667052782983, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.2715808090300613, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.17670022037887967, enabled: true}
