taugait_genome: 1
method: hyperneat
info:
  distance: 0.11571562348210564
  fitness: 0.8684577513816223
  fitness_distance: 0.8684577513816223
  fitness_frequency: 10
  generation: 1
  phi_0: 1.2500000000000253
  phi_1: 1.4000000000000283
  phi_2: 1.4000000000000283
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 10
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7706091135010131, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.9737919207708965, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.04097011021998176, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.9609573952803658, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.01337632241806097, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 2.1546878782519148, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.029980411287328146, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.37479632924742734, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.19411673879612446, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.6758634054651285, enabled: true}
