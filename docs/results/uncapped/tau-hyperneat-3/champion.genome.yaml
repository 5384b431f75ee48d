# checksum f0abd4a5c7da9a3f
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.9751056950008956
  fitness: 19.751056950008955
  fitness_distance: 19.751056950008955
  fitness_frequency: 10
  generation: 85
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 8502
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 2.2225208790739663, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.8631103759727471, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.2675225338792142, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 2.1737416677279207, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.7010680453600701, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.992706576540296, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.43935428133935384, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.5945859231634663, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -1.500894983507032, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -1.0359114436381045, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -1.330647016028934, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 3.046732449303271, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
