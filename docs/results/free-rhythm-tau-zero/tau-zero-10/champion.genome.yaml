# checksum 95e5935731c706d9
taugait_genome: 1
method: tau-zero
info:
  distance: 0.26450923082279637
  fitness: 1.8443496911088832
  fitness_distance: 1.8443496911088832
  fitness_frequency: 7.490053370283166
  generation: 54
  phi_0: 2.0500000000000416
  phi_1: 2.6500000000000536
  phi_2: 1.8500000000000374
  phi_3: 1.9000000000000383
  phi_4: 1.0000000000000202
genome:
  id: 5476
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: gaussian}
    - {id: 11, kind: hidden, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.3446061680363196, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.7805104741470936, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 3.195806280842629, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 3.330965719063711, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -3.402074189009622, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.3392564687560744, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.6714798844363512, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.3049482837496902, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -3.9058595304008836, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.2801432460087145, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.1413115760968222, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -1.5778299843878383, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8751141208696751, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 2.323947178888961, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.5128780847702016, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.7978846571829186, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.8242151714454861, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.3310874371991554, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.7102489365652966, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -2.167036413516283, enabled: true}
    - {innovation: 24, source: 1, target: 11, weight: 0.8250480521993468, enabled: true}
    - {innovation: 25, source: 11, target: 8, weight: 1.2402280074148586, enabled: true}
