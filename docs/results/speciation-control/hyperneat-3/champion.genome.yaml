# checksum 1a6027cd84cc71af
taugait_genome: 1
method: hyperneat
info:
  distance: 1.0187135300196344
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
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.012733719003959088, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.9845843233768712, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.25623033879308516, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.9796790112817584, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.0018534937985994586, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.2297542403673815, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.5024890321045488, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.28210304133884884, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.254389008491833, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.8390840413227317, enabled: true}
