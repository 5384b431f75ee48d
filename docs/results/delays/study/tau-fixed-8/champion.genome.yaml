# checksum fnv1a64 2f52a4f03a570aee
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.5604194451664022
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 13
  phi_0: 1.7500000000000355
  phi_1: 1.8000000000000365
  phi_2: 1.8000000000000365
  phi_3: 1.7500000000000355
  phi_4: 1.7000000000000344
genome:
  id: 1370
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9988441295338903, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.4178687716369005, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.6526046012297673, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.0888709061827186, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.05926719776917236, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.2957373547873511, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.14828058876823796, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.29501676178014913, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.8168570538202993, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5591560069243806, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.9538617315619322, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.41563148615589984, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.369380384564632, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.392942430875779, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -1.1020059246482181, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.23049316042119627, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.7651019166430835, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 2.2897383532469875, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.6267202776920853, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.4907327705071943, enabled: true}
