# checksum fnv1a64 f45b373d1a0742f8
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 0.36593068470760437
  fitness: 2.8468067175749656
  fitness_distance: 2.8468067175749656
  fitness_frequency: 5.03799823563444
  generation: 1
  phi_0: 2.150000000000044
  phi_1: 2.150000000000044
  phi_2: 2.2000000000000446
  phi_3: 2.1000000000000427
  phi_4: 2.1000000000000427
genome:
  id: 145
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.7479012403336578, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.08456040336317128, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9454651170222639, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.6338418243892112, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.028565433967294, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.8316227492753752, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.3518301541956943, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.2814520629210252, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5759883266718433, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.18835264206601376, enabled: true}
