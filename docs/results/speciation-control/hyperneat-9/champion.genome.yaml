# checksum 695f7ef68978e531
taugait_genome: 1
method: hyperneat
info:
  distance: 1.0868565689229872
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
  id: 349
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.030762161145085676, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.45096011410309395, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.655133025123126, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.44486435303822897, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.19889190960365943, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.44318309441139453, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.04504419831711762, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.690174165551168, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.7891298407499612, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.17878818350142045, enabled: true}
