# checksum cf4a5f53b1e335ed
taugait_genome: 1
method: tau-zero
info:
  distance: 0.27547798329765555
  fitness: 1.6898265817498626
  fitness_distance: 1.9389994950620313
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 291
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.9438440410163672, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.48134358586190795, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.5122445457630072, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.08503821940534118, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.037462091610299605, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.7425095199054014, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.6710378247043596, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.4960898786383111, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.42011918344011223, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6388216313113415, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.8623860524967908, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.8184661303494736, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.8780738252902824, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.3670626654769834, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.3814889323474513, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.0119111317463967, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.9901081623645427, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.0055068767444852, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.2533892980908503, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.11306136666723354, enabled: true}
