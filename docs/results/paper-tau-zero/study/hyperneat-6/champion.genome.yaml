# checksum fnv1a64 b9abeb8aa0165326
taugait_genome: 1
method: hyperneat
info:
  distance: 1.034756239526495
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
  id: 252
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9947168156894277, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.0075856664444292, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.04490378963169239, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.5208462282604218, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.0665934125135734, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.45789457124705757, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.0027720879469397275, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.5111021445096802, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.41795237733059293, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.8700899332144405, enabled: true}
