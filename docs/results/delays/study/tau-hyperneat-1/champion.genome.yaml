# checksum fnv1a64 1364ff7646b82f36
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.283941847961855
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 15
  phi_0: 1.9000000000000385
  phi_1: 1.8500000000000374
  phi_2: 1.9000000000000385
  phi_3: 1.9000000000000385
  phi_4: 1.9000000000000385
genome:
  id: 1551
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.3000079933066502, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.771313983976054, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.9150524966587318, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.1056869023228448, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.8034239804576662, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9043276620015945, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5565782697731406, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.26466256740385, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.6302344242490925, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 2.3541826757472837, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.03312529660786727, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 1.3789117073207657, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.516583322302835, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.6551806649179304, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 1.6318484406366378, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.8986862363727979, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.532712693413483, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.7636684679146512, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 2.7758731743781526, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.2917166020581725, enabled: true}
