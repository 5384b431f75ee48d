# checksum bbd7f47c5e988616
taugait_genome: 1
method: hyperneat
info:
  distance: 1.557449839962886
  fitness: 15.57449839962886
  fitness_distance: 15.57449839962886
  fitness_frequency: 10
  generation: 66
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 6630
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.14651131666357908, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.22841932261973802, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.676348006523859, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3894104665017255, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.9760537022722469, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.25942284978962493, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5571305018379918, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.958533983041198, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.5480876233312504, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.4609630099526133, enabled: true}
