# checksum 65a98b9f6d6101ed
taugait_genome: 1
method: hyperneat
info:
  distance: 1.0331198113179327
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.4000000000000283
  phi_3: 1.2500000000000253
  phi_4: 1.3000000000000262
genome:
  id: 383
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: gaussian}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.7742960011666438, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.5019890758877825, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.3445747707610438, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.19534829613773996, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.5531426201456817, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3378957597953067, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5825038562905132, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.15905337523442342, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5475393821344305, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.5962607776503006, enabled: true}
