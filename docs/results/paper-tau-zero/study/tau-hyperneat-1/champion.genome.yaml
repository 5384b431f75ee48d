# checksum fnv1a64 ce1d27d9f74c59e6
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.3454986331995198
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
  id: 318
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: cosine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.28516154788738746, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.106175422640588, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.82844818724482, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.08411175106493196, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.4977549522374487, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.5007952679147507, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.03312630143007844, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.27844692489196565, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.05125130087709895, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.8341531290379061, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.07954774095780515, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.744707603533058, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.1774208635439575, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.052774100470528884, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.14144986007808158, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.527992999290156, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.3776446251610376, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.9922700335961634, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.4787917834955983, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.6384009441183982, enabled: true}
