# checksum 1f3569793eee67e4
taugait_genome: 1
method: hyperneat
info:
  distance: 0.291373690569413
  fitness: 2.0820697018369665
  fitness_distance: 2.0820697018369665
  fitness_frequency: 3.56870097983431
  generation: 61
  phi_0: 0.5000000000000101
  phi_1: 2.4000000000000483
  phi_2: 2.4000000000000483
  phi_3: 0.5000000000000101
  phi_4: 0
genome:
  id: 6175
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.8725689579382807, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -3.407751061322505, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.2590970321492412, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -3.1348237417455724, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.0036490016059834, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.12471981909076182, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.1617019310595358, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6806223573698711, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 2.6309659299601984, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.1954201233603194, enabled: true}
