# checksum fnv1a64 5c6a9c4ac9cb7e2f
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.002389290012133
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 11
  phi_0: 1.6000000000000325
  phi_1: 1.6000000000000325
  phi_2: 1.6000000000000325
  phi_3: 1.6000000000000325
  phi_4: 1.6000000000000325
genome:
  id: 1188
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.6883974293181728, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8982076967608954, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.5662788678303416, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.5450675824445963, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.2238579050840493, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.7808299000116697, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.6404705475018413, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.981862106646253, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.09034634248769173, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.12249548693290457, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.8241356285548884, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.7675347791137468, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.664647317668392, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.8741201403244324, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.9600464600308978, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.19572952406499278, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.3540035986894021, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -3.495382113235287, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.3435011837635142, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 2.085022069747569, enabled: true}
