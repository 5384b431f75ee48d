# checksum acccf28c2d56ecdd
taugait_genome: 1
method: hyperneat
info:
  distance: 1.8517590442379823
  fitness: 18.517590442379824
  fitness_distance: 18.517590442379824
  fitness_frequency: 10
  generation: 73
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 7387
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: cosine}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.4634798530993407, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
