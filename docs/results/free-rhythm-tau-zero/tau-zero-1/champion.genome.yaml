# checksum ae07f9d63ed7fd2e
taugait_genome: 1
method: tau-zero
info:
  distance: 0.3639102039961495
  fitness: 2.8240672375572378
  fitness_distance: 2.8240672375572378
  fitness_frequency: 3.35392440598188
  generation: 20
  phi_0: 0
  phi_1: 0
  phi_2: 2.1000000000000427
  phi_3: 0.6500000000000132
  phi_4: 0
genome:
  id: 2031
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: gaussian}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.266134798956344, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4628915531186035, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.6137156829989044, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.6046468763380679, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.6596929372912174, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.4987986685260712, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.162467433599497, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.46658606750652, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.2626041652209973, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.34859423128097194, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.42030356722074125, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.4264936583870915, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.5757592817321457, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.8375938509703222, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.8203907303303899, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.0999102540923338, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.6489215180387375, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -2.122785071601922, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.8849757101734275, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.5097113680804974, enabled: true}
