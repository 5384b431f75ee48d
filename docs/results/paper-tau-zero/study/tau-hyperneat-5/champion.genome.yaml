# checksum fnv1a64 6e91e88c8572efb0
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.115585030830493
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 0
  phi_0: 1.3000000000000262
  phi_1: 1.3500000000000272
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 77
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
    - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
