# checksum fnv1a64 7990faa7b09215dd
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 0.787281558396331
  fitness: 8.681389051766828
  fitness_distance: 8.681389051766828
  fitness_frequency: 10
  generation: 49
  phi_0: 1.4000000000000283
  phi_1: 1.4000000000000283
  phi_2: 1.4000000000000283
  phi_3: 1.4000000000000283
  phi_4: 1.4000000000000283
genome:
  id: 4943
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
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.3053860766594767, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.6662163274109647, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.2329997982379266, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.9714450896494002, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.6093678230973902, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.7541731065726032, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.1707808635347361, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.8588124379796123, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.2041305295940663, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.025733448499205336, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.29903033371478305, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.4322237303576224, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.42087613269817203, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.11292029036706386, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.8200571367378531, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.5824088495774549, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.562506058531576, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.7798526264039967, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.03259052445595745, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.8745358518564474, enabled: true}
