# checksum fnv1a64 63cef040cf51603e
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.8114143669279765
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 11
  phi_0: 1.7000000000000344
  phi_1: 1.7000000000000344
  phi_2: 1.7000000000000344
  phi_3: 1.7000000000000344
  phi_4: 1.7000000000000344
genome:
  id: 1131
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
