# checksum fnv1a64 68c9657917f2cca7
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.1023229298670094
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 10
  phi_0: 0.9000000000000182
  phi_1: 1.250000000000009
  phi_2: 0.8000000000000163
  phi_3: 1.250000000000009
  phi_4: 0.9000000000000182
genome:
  id: 1019
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.23738766342182727, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6121776693779641, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.7305145595208838, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.35561434686960847, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.095066330533081, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.32713813465812336, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.34324434629635875, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.3600629539303637, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.0149754883689497, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.6338832499544682, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.07065024141162929, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.7767862823680958, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.05437192015490694, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.4139915994646297, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.43707321830258655, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.9638835516076394, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.24076604939083363, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.5192450286464723, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.05127577787099993, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.35736111396734166, enabled: true}
