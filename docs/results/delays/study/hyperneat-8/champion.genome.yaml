# checksum fnv1a64 596784a07a7ab88f
taugait_genome: 1
method: hyperneat
info:
  distance: 0.42103845509408055
  fitness: 3.508175573600449
  fitness_distance: 3.508175573600449
  fitness_frequency: 5.037998235634509
  generation: 62
  phi_0: 2.150000000000044
  phi_1: 2.150000000000044
  phi_2: 2.1000000000000223
  phi_3: 2.1000000000000223
  phi_4: 2.2000000000000446
genome:
  id: 6274
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: cosine}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.8906407899694602, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.7369721735931344, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.8306083293529871, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.36218830538548774, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.8651578076808247, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.267907868973616, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.32767039196397374, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.7147931081572365, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5904252182704725, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.1152977035993947, enabled: true}
