# checksum fnv1a64 428be2a8f23545d0
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.216087082839836
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 7
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 754
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.37420563440534343, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5320559631686548, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9013666618025191, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.8462241067442124, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9429476980624938, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.8250138575037524, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.1375309287032205, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.173902090707208, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.1489185333780614, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7380063189208257, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.3008980360932956, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.36986805844258813, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -1.8901353438588369, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.4059874868537392, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.1742324192383066, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.09409097650341203, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.8339973771584268, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.545498358197886, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.05262736796866305, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.5817994322336484, enabled: true}
