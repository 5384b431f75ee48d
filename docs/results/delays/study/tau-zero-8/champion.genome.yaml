# checksum fnv1a64 b812407be6e0a250
taugait_genome: 1
method: tau-zero
info:
  distance: 0.2731592327637553
  fitness: 1.0124278957322732
  fitness_distance: 1.918714446422215
  fitness_frequency: 1.0124278957322732
  generation: 73
  phi_0: 2.8
  phi_1: 2.8
  phi_2: 2.8
  phi_3: 2.9000000000000585
  phi_4: 2.8
genome:
  id: 7366
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 2.118674341881474, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.17462063751425905, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 2.6280307105858265, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.05928174605862746, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.8165837368362117, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9381793644426095, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.2911863981571285, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.0446565629929192, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.228352633669999, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -2.2504990647637153, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.23377542898722659, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.1877675220909782, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.0428887123770192, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.4658178890747995, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.010455529709173905, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.0141340493553654, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5424700872218202, enabled: true}
