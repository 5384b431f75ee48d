# checksum fnv1a64 79f615d0623d7708
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1793409790559841
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 91
  phi_0: 1.1000000000000223
  phi_1: 1.1000000000000223
  phi_2: 1.1000000000000223
  phi_3: 1.1000000000000223
  phi_4: 1.1000000000000223
genome:
  id: 9156
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.13134498047286103, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.7294053855946434, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.1730489755492277, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.2890584532091356, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.11927986490135645, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.004460635344865738, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.37538553990623047, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.5282936172090196, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.8942265723851934, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.9761197270455209, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.1028768870098169, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.10844375746726409, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.037009943756510344, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.6703114964616377, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.45408453721424036, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.6003733744305839, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.20166810678679914, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.7073128509497604, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.8281307989749216, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.869031993703913, enabled: true}
