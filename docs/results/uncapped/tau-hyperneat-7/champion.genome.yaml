# checksum 88c013db66d3b20e
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.6871466789696807
  fitness: 16.871466789696807
  fitness_distance: 16.871466789696807
  fitness_frequency: 10
  generation: 10
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1081
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.011557353891843647, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.9847590210982036, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.24621253417902633, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.7830513349170762, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.6099922743429497, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.8899165328469578, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7156621153400351, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6214906721588804, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.2410133415607017, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5893676381914742, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.7589079312602531, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.04100299587382683, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.4061798476102996, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.532747644113477, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.30886999642368684, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.08171457266923533, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.6178455126082678, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.06163865226540299, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.0319537033029507, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.48685090077587667, enabled: true}
