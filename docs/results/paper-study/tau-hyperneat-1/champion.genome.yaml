taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.3402164833138417
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3500000000000272
  phi_4: 1.3000000000000262
genome:
  id: 549
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.5012406350963741, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.15197487962157208, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.35615969490660504, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.4395099582368736, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.2764256194198447, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.8364237260124816, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.1406722101096018, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.8114867762099445, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.0652167838742114, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5550028242442413, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.13062372722536786, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.2138820724722934, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 2.1738023024696393, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.0638443048722461, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6192857820008815, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.8759025203340056, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.7518107178296833, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.9492341485191882, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.45734495613268716, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.36340777064016055, enabled: true}
