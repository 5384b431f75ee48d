# checksum 31a75a6f7a3e6a9f
taugait_genome: 1
method: hyperneat
info:
  distance: 1.0980504461996918
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 6
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 648
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.0764006092604163, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.2884267972848729, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.6137196500752178, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.7213784014587041, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.9691404039625525, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.9967964428513251, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.4442157892510243, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 2.265245360211335, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.2306469681881041, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.47736365877486353, enabled: true}
