# checksum fnv1a64 66cd3654a1b7690d
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.0492596186406564
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 6
  phi_0: 1.4500000000000295
  phi_1: 1.4500000000000295
  phi_2: 1.5000000000000304
  phi_3: 1.5000000000000304
  phi_4: 1.4000000000000283
genome:
  id: 631
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: gaussian}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.3906024473388059, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.7195197412703807, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 1.0476570220647674, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.6557559245591342, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.0249206684429093, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.47525347326741296, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.8005219947092221, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6700080726258731, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.1197277625810798, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.1669774656378089, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.19038467348724164, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.11002453765297693, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.4133916710904802, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.1662860359567642, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.3925138533319745, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.20115838063223168, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.20073626538422285, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.46638655300255344, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.5741468662017122, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.6226132323275961, enabled: true}
