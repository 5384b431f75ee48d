# checksum f839733b32097b82
taugait_genome: 1
method: hyperneat
info:
  distance: 2.266989582012617
  fitness: 22.669895820126168
  fitness_distance: 22.669895820126168
  fitness_frequency: 10
  generation: 34
  phi_0: 1.3000000000000262
  phi_1: 1.9500000000000393
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 3415
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.4855162518864564, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.7679886690406186, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.26222844350243935, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.0346907571745887, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.9535413247885178, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.46742312902948435, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.10052072901985487, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.014943535077925063, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.5862142862470896, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.2071022303209258, enabled: true}
