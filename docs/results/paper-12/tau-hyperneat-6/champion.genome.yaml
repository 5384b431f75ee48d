# checksum 346a0efd870c5084
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.2136266906535556
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 12
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1213
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7824196566537412, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.3552487451483302, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.3494419226235088, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.4960302604251363, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.7168464224520413, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.050009609089987375, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.21525060224813478, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6930465125794798, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.47981515730088686, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.19626882596247558, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.34943448124530085, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.38040767374069384, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.5234530235944787, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.4874715337452069, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.2575311986572442, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.9180838690230047, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.41714709634261776, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.19086258401910294, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.8233139504643, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.1345355783735367, enabled: true}
