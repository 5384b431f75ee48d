# checksum fnv1a64 cfb742196b6bf8ce
taugait_genome: 1
method: tau-zero
info:
  distance: 0.2962633648019681
  fitness: 2.127491702562216
  fitness_distance: 2.127491702562216
  fitness_frequency: 6.238553585396857
  generation: 85
  phi_0: 2
  phi_1: 2
  phi_2: 2
  phi_3: 2
  phi_4: 2
genome:
  id: 8516
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: gaussian}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.9578404556570383, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.025825147577984542, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.9253259102819338, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.058596869123269, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.9500285423075885, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.2891210627761944, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.7891684902533155, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.8225329945795274, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.06870865885592442, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.6710960955164238, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.6915126450933301, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -2.040584614395377, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.8660512049262346, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.6697390462378343, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.06670173110276384, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.6253458149816495, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.5377485947220675, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.484648830724544, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.9157046336343966, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5890954177571173, enabled: true}
