# checksum fnv1a64 c2764f2f693c1e55
taugait_genome: 1
method: hyperneat
info:
  distance: 0.007725245588670719
  fitness: 0.46101780219206223
  fitness_distance: 0.46101780219206223
  fitness_frequency: 2
  generation: 23
  phi_0: 33.30000000000067
  phi_1: 33.30000000000067
  phi_2: 11.1
  phi_3: 21.6
  phi_4: 0.8
genome:
  id: 2368
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.30594044818738464, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.4777281075716069, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.6880717008884409, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3365094969818786, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.009964685431539, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.697305496500995, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.041671580865124416, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7489738882054713, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.35762460618229386, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.3713752815766913, enabled: true}
