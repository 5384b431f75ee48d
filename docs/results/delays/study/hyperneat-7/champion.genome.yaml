# checksum fnv1a64 3f22ebb7dbe6d3a2
taugait_genome: 1
method: hyperneat
info:
  distance: 0.4138525587366073
  fitness: 3.4175793956560203
  fitness_distance: 3.4175793956560203
  fitness_frequency: 10
  generation: 96
  phi_0: 1.6
  phi_1: 1.6500000000000172
  phi_2: 1.7000000000000184
  phi_3: 1.6
  phi_4: 1.6
genome:
  id: 9613
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -3.730624872686164, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.6599896898062855, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -5.78731916369544, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.660989367053368, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -2.923847568007907, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.1880764399122234, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.4087716873462015, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.21031609696779796, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.1246093394708874, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -4.062505583659051, enabled: true}
