# checksum fnv1a64 c8e3864b7bef268c
taugait_genome: 1
method: hyperneat
info:
  distance: 0.6580034901366348
  fitness: 5.699411074797313e-07
  fitness_distance: 6.93846142408791
  fitness_frequency: 5.699411074797313e-07
  generation: 31
  phi_0: 5.300000000000107
  phi_1: 5.350000000000108
  phi_2: 5.40000000000011
  phi_3: 5.40000000000011
  phi_4: 5.40000000000011
genome:
  id: 3153
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.1814642291439943, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5303993543484713, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.44690822314482515, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.6763907565656835, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.05438480298849524, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.9405155613643195, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.0037588659338800845, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6793114218008067, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.059806264478007964, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.47173068532485884, enabled: true}
