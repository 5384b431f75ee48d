# checksum b67861e1d3d757b6
taugait_genome: 1
method: hyperneat
info:
  distance: 0.4137396180412092
  fitness: 3.4161655306373677
  fitness_distance: 3.4161655306373677
  fitness_frequency: 5.501592972199096
  generation: 54
  phi_0: 1.7000000000000344
  phi_1: 2.900000000000059
  phi_2: 0.5000000000000101
  phi_3: 0
  phi_4: 1.0000000000000202
genome:
  id: 5408
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.15217122476695377, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.8248929738883553, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.037028173615166, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -3.2585650536425925, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 3.5910085776208125, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.05450055021211285, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.24540157109647892, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.6312022957504471, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -3.5307891260961557, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.9735687448227774, enabled: true}
