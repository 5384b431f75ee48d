# checksum fnv1a64 34dc9208d0bc27e3
taugait_genome: 1
method: tau-zero
info:
  distance: 0.27977877292442627
  fitness: 1.9770175440224018
  fitness_distance: 1.9770175440224018
  fitness_frequency: 3.0415918442931793
  generation: 7
  phi_0: 2.4
  phi_1: 2.4
  phi_2: 2.4
  phi_3: 2.4
  phi_4: 2.4
genome:
  id: 709
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.3516142976978697, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.3753673756887268, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.36252084233200144, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.7549947964673396, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.4021998993541746, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.4612535611147722, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.52574594207531, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.4069723413204371, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.6802602306262764, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.1618030784750389, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.8473701538073743, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.1837837297400361, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.173146844357048, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.22831082837064903, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.8733735183108824, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.1615813214342297, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.5534907294852899, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -1.0896255992013157, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.9661996774027496, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.3483394784862206, enabled: true}
