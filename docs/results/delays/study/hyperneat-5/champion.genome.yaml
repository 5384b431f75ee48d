# checksum fnv1a64 1cb83b1886d9df68
taugait_genome: 1
method: hyperneat
info:
  distance: 0.1534680688443554
  fitness: 1.0651963227546797
  fitness_distance: 1.0651963227546797
  fitness_frequency: 10
  generation: 87
  phi_0: 1.6
  phi_1: 1.8000000000000365
  phi_2: 1.6
  phi_3: 1.6
  phi_4: 1.6
genome:
  id: 8765
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.792272338171943, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.37379526600812024, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.8642530375087798, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.6737894682139336, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.6036481481919593, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.10793217467801752, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.28436175222774307, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.43915506647755503, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.3161224318886623, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.34069524348970925, enabled: true}
