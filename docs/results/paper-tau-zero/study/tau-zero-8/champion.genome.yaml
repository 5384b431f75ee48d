# checksum fnv1a64 393deb9ef50d489a
taugait_genome: 1
method: tau-zero
info:
  distance: 1.0691171572046827
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3500000000000272
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 350
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.910933765041497, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6490966659104778, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.8494488872887944, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.3545192567076528, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.2208895130857385, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.9045004123713833, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.6477506716728274, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.9230355364291258, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.6135647414761518, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.616667501772661, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.8927648175116294, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.6816185285682046, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.9345125287548075, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.5569567799143245, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.8060551337866324, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.5507819215121417, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.37624025726106014, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.0076580308881557535, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.24442203661709794, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.9806958416131994, enabled: true}
