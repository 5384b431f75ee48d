# checksum b0d6e058887ffb2d
taugait_genome: 1
method: tau-zero
info:
  distance: 0.4782331740007444
  fitness: 2.337971523912418
  fitness_distance: 4.270936624833247
  fitness_frequency: 2.337971523912418
  generation: 30
  phi_0: 5.300000000000107
  phi_1: 4.850000000000098
  phi_2: 1.3500000000000274
  phi_3: 5.700000000000115
  phi_4: 0
genome:
  id: 3048
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6160217888798742, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 2.43722157620471, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.899305594945227, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.5403048451018804, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.694214299719399, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.5874177800516416, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.45035044096361854, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.0010447169273941626, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 2.761415009143705, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.0197626572093323, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.1546430888177208, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 1.4840050413562895, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -1.001952930211263, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.9925700469187921, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.40067832982745405, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.13083504918151123, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.08542401869560468, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.4789763045460167, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.350129106373331, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.3545070269811953, enabled: true}
