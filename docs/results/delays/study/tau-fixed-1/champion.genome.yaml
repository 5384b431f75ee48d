# checksum fnv1a64 17e2cefa5ce8f62e
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.1188085326747375
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 18
  phi_0: 1.9000000000000385
  phi_1: 1.9000000000000385
  phi_2: 1.9000000000000385
  phi_3: 1.9500000000000395
  phi_4: 1.9000000000000385
genome:
  id: 1864
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: identity}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: gaussian}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: gaussian}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.8420608560656806, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.20456612798037657, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.619982329861857, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.2719194141425551, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.5865856903634412, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.6955461413751809, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.008313257689002054, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.4490196759152021, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.548766496808675, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.6905890053966917, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.6892736871466474, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.5166899045249547, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.5611321363639603, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.4404458210493472, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.3863479987084735, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.2546942451587453, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 2.1281301933173142, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.0205364356310898, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.1470398703474012, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.029446873047178142, enabled: true}
