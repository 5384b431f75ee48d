# checksum 37e0c7da4ed1907e
taugait_genome: 1
method: hyperneat
info:
  distance: 0.24932507281880714
  fitness: 1.718767472692523
  fitness_distance: 1.718767472692523
  fitness_frequency: 4.192307736121972
  generation: 5
  phi_0: 0
  phi_1: 1.8500000000000374
  phi_2: 0
  phi_3: 0.6000000000000122
  phi_4: 0
genome:
  id: 569
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.003611503232787373, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.042656942463708034, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.2237135071519643, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.6286276825314341, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.4951669103074958, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3754574953081935, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.4551307595710923, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.9595775764186403, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.36651699561124, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.3037129690591913, enabled: true}
