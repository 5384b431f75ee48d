# checksum 79f1e9e4f9ff9ba5
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1907192741089019
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 11
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1182
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.3389444170421001, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -3.1985895162070035, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.10894556950301482, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.833264016716809, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.021663191644849755, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.2730717820249082, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.03914885553501346, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6339392264977814, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.2762683262462884, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.8390260808875893, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.5303626381910922, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.18168516826042636, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8136313189240311, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.41871620296070056, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.7299309785773529, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.03882628131475663, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.6248696334218703, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.017908450714644253, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.7147671379510312, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.7294838732593486, enabled: true}
