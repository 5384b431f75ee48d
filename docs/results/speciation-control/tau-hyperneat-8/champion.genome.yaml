# checksum d83003266167a4c5
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1874935975232552
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 452
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.3050865669775195, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.303670956871105, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -2.0768163656039706, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.5961561748222053, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.25091746115514874, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.741439201389282, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.4861913357563878, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.36420491228516, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9245065471400313, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.5427613045679176, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.21535571350584176, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.5036469450403599, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.11692274944504805, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.13169495892977645, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -1.020203241183173, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.34892002910140407, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.2641765192129939, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.8957780962027291, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.5117740084562782, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.7030070965911892, enabled: true}
