# checksum fnv1a64 4149360983cf43a8
taugait_genome: 1
method: tau-zero
info:
  distance: 1.02238711516968
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.3500000000000272
  phi_1: 1.7500000000000355
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 452
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.2574718925832882, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.5797194977197566, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.4427961730338865, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.1809676978508579, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.3565108937940673, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9643242269119187, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.662320294679372, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.2869341501241265, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.2912978738983618, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.16679761347380634, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.9788929753373944, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.7302152774520079, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.2519995266495721, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.2052641252226418, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.20308856347451598, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.9425956884730777, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.8573026942751829, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.8039487083798607, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.5741482709666834, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.6364610746918191, enabled: true}
