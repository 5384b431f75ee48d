# checksum fnv1a64 f1ce5ee8f5c171cd
taugait_genome: 1
method: tau-zero
info:
  distance: 1.1239543799379277
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 5
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 530
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.4151667353410424, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.29093070622402395, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.3716328604105885, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.27803119182304886, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.2413002877637811, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.4011372655498926, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.028499725820893218, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.41801134140173324, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.9135382086500192, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.3708735018264544, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.920321972212716, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.8359678517389197, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.5877792857003328, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.9375231677305886, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.9339071683960296, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.4775308929440951, enabled: true}
