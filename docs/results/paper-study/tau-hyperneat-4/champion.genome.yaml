taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0819378417063739
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 11
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1178
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.6799918211578222, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.8319813034129266, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.14022236326160586, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.2296024288225353, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.0001331688741688, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 1.2095806932237037, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.3503622305483864, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.7429764080647332, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.33934710187040273, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -2.459110547412948, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.19782841064523615, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.05714947838852902, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.43051319063874816, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.17426322488644713, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.41671490164319847, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.7217899636396323, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.6557116477651541, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.770471340087689, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.348368086508236, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.8146587854643812, enabled: true}
