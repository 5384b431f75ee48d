# checksum f10fc91d29f235db
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.433583911017937
  fitness: 8.337965316349973
  fitness_distance: 10
  fitness_frequency: 8.337965316349973
  generation: 20
  phi_0: 1.1000000000000223
  phi_1: 0.7000000000000142
  phi_2: 0.9500000000000193
  phi_3: 0.9500000000000193
  phi_4: 0
genome:
  id: 2027
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: gaussian}
    - {id: 6, kind: output, activation: identity}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.6249305726956673, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.4824303187614071, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.1444329737606519, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.10213252489292568, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -2.5995342035306748, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.2980048129135575, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.4383675963163721, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.37979887920003885, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9432032559568606, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.34466153383057674, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.049488412663673736, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.9633490355209289, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.22853856543305678, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.3404719480707028, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.489159965624839, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.2107194824230356, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.8826789642466208, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.4177155915034531, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.541969304744452, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -1.0292354039152212, enabled: true}
