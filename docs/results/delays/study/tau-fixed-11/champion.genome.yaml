# checksum fnv1a64 e16d122f61b0dd9f
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.0709929413630694
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.5000000000000304
  phi_1: 1.5000000000000304
  phi_2: 1.5000000000000304
  phi_3: 1.5000000000000304
  phi_4: 1.5000000000000304
genome:
  id: 557
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.48169531903880963, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6891721291392126, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.055712923065317055, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.12717990203122143, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.7179244813919697, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.6009565807826875, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.8319971397561714, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.0651883594664695, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.8576748131219116, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6732902238534808, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.7263204367264248, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.7599995260328365, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.4328195970515485, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.0708937361318174, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6541030808261912, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 2.2213753359230095, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.958351054178354, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.2547478777886807, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.14469028301172948, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.9426000355565706, enabled: true}
