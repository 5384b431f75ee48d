# checksum fnv1a64 295c3184e42f94f7
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.5381498381353806
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 336
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.347978305315745, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.13195319924081717, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.21938488108245102, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.3763904640295883, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.20125873461768995, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3199035979209477, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.28456215578265304, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.7434416655069231, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.05684398159840784, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.47900652113163933, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.9417818394143587, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.7368596004662358, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.03866755432028879, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.09350891239778569, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.16106295528371883, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.5762760460943347, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.9008656203613381, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.9561483754617932, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.10598363137593725, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.7627309569953862, enabled: true}
