# checksum fnv1a64 a90dd48cde0bb94d
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.7096077876054543
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 6
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 692
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.0847442600965416, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.12306756685827097, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.3060042058531528, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.8573417953177059, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.18735833489725173, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.5647010955421391, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.203999407411577, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.42130465077275764, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9202488720967745, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.6709608667981449, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.19706124735332486, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.5139312584272133, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.4206092153554535, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.14224712665482137, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.2018258843164469, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 3.0591074119748667, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -2.2342853367191076, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.6868015791900699, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.0562289646075895, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.7142705331204418, enabled: true}
