# checksum 7fa3f0fb6d2ec0f9
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.241575617631415
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 47
  phi_0: 1.5000000000000304
  phi_1: 1.4500000000000295
  phi_2: 1.4500000000000295
  phi_3: 1.4500000000000295
  phi_4: 1.4000000000000283
genome:
  id: 4703
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: gaussian}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.9385196140874956, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4719575424114473, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9181000245832538, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.9026289447328453, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.5313622568194545, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.30943858895843673, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.0369754927680779, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.3092296046264063, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.0977283145286652, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6109151975882846, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.292970800914215, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.8083207926663623, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.3279519387894236, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.8315151647329108, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.561888563086888, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.20856875668809932, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -2.2536138488667934, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.37299104426677027, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.3953342140513133, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.917400046875519, enabled: true}
