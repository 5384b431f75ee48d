# checksum fnv1a64 ae0abcd3e2b3574f
taugait_genome: 1
method: hyperneat
info:
  distance: 0.08143278091205208
  fitness: 0.7159228766831722
  fitness_distance: 0.7159228766831722
  fitness_frequency: 6.238553585396507
  generation: 82
  phi_0: 2.0000000000000404
  phi_1: 2.0000000000000404
  phi_2: 2.0000000000000404
  phi_3: 2.0000000000000404
  phi_4: 2.0000000000000404
genome:
  id: 8237
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.24354021354136268, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6254016084988252, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.6437396596731537, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.07182049902456433, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.5466219600375659, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.9043652097453568, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.07442814698422207, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.8610364270211082, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.2805600769962509, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6286204217803394, enabled: true}
