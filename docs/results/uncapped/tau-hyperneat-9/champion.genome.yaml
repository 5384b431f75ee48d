# checksum f75179f7a3907dfa
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.5693228071156218
  fitness: 15.693228071156218
  fitness_distance: 15.693228071156218
  fitness_frequency: 10
  generation: 33
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 3390
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.48929210385832234, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.15078507665556098, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.7372882545347379, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.2894247144333675, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.5077208329772755, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.8363223837873113, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.407841825539161, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.49884207367065675, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 2.3057029925235546, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.4942420217899641, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.8565038613078169, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -1.8597785614997477, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.2671517270464827, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.7759159241854556, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.18792613727011337, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.4297019934488622, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.9670172044663823, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.46918620885682527, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 4.197281196432042, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.083460815789236, enabled: true}
