# checksum 1d0915b219409009
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.3097853292977608
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 20
  phi_0: 1.8500000000000374
  phi_1: 1.8500000000000374
  phi_2: 1.8500000000000374
  phi_3: 1.8500000000000374
  phi_4: 1.2000000000000244
genome:
  id: 2099
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.5372854965087691, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 2.4293088571067845, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.5570545095881776, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.6575751460647972, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 1.6840563627791543, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.1802514499515318, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.009628047035487, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.7348316787959165, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.28601174960843617, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6083703473198425, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.1608120807397393, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.020554865597134903, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.1226064035559453, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.6527685020129355, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.46470745120663515, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.22507286746676677, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.7913281288351528, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.40877172749678115, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.24603146821095123, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.7601436012728335, enabled: true}
