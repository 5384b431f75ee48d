# checksum fnv1a64 b7520052ea6106fd
taugait_genome: 1
method: tau-zero
info:
  distance: 0.04003035654473152
  fitness: 0.29604008479087407
  fitness_distance: 0.5614498794826794
  fitness_frequency: 0.29604008479087407
  generation: 82
  phi_0: 3.200000000000065
  phi_1: 3.200000000000065
  phi_2: 3.200000000000065
  phi_3: 3.200000000000065
  phi_4: 3.1000000000000627
genome:
  id: 8202
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: gaussian}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.47975788571323164, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.34645705852984165, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.2544913644303186, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.27777169887279535, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.8904930455253383, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -1.3252539783381836, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.6061665375406076, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.5577059406966575, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.8203249206838706, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.7748328653435699, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.99161095689375, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.5473324971137723, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.4345430605473252, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.26551939561522425, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.6734292733345009, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.027541421577464198, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.3393855025096495, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 2.1791781394954057, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.14420113418696112, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.9761054906471227, enabled: true}
