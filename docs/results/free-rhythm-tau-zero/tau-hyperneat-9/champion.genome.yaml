# checksum e2301f118b77548c
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.3516241724448221
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 18
  phi_0: 1.6000000000000325
  phi_1: 1.6000000000000325
  phi_2: 1.6000000000000325
  phi_3: 1.6000000000000325
  phi_4: 1.6000000000000325
genome:
  id: 1828
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.1647093846268857, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.724422444204448, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.3258339051140235, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.1183001744266154, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.3097049862665859, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.006444728446254155, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.8624046692911551, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.3534883027559768, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.4826049057062437, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.8038167750407699, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.9219567926319822, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.9336808344297005, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.7839024108094458, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.17198912044189352, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.3392135787967323, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.90790336823338, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.5930734721246829, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.4037833643206039, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.708057508696649, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.4032464691515665, enabled: true}
