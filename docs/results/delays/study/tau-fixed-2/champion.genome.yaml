# checksum fnv1a64 830fa58be757fdfa
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.585592597270373
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.4000000000000283
  phi_3: 1.4000000000000283
  phi_4: 1.4000000000000283
genome:
  id: 321
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6666351520148945, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.5408676367459431, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.664296269532112, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.0626388991219819, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.48180403743286515, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.648578191982244, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.0737383302177301, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.7682251425238467, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.40449307353511266, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.4948222782266831, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.021079785028367992, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.15598348118321503, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.49544176626193814, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.5372554865549292, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.743357616341322, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.668817854206531, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.25940938996634477, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.2541816124642147, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.5492067448027753, enabled: true}
