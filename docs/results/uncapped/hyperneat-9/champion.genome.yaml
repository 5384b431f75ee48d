# checksum a17efd5399fdaf37
taugait_genome: 1
method: hyperneat
info:
  distance: 1.7417412073454726
  fitness: 17.417412073454727
  fitness_distance: 17.417412073454727
  fitness_frequency: 10
  generation: 81
  phi_0: 1.3000000000000262
  phi_1: 1.3500000000000272
  phi_2: 1.3500000000000272
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 8125
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.1586718408126, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.985864264988862, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.7685277952755784, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.9733927081537348, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -2.775047002828119, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.42426895271073783, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -2.325009882942927, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.727754521944211, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 2.093976344348689, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6448539459868772, enabled: true}
