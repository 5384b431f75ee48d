# checksum 54fa0ad7e539eff4
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 0.992629010891552
  fitness: 9.99830228536441
  fitness_distance: 9.99830228536441
  fitness_frequency: 10
  generation: 97
  phi_0: 1.4000000000000283
  phi_1: 0.9000000000000182
  phi_2: 0.9500000000000193
  phi_3: 1.4000000000000283
  phi_4: 0.9000000000000182
genome:
  id: 9714
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.9562089552198012, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8995698701979373, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.40620647832117773, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.2675734301785377, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 4.069337299840509, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.5907772176089408, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.8581036850995654, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.4870838248394855, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.6080100031493003, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.522879139641197, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.494233881797848, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.5504297074093577, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 3.3790122011056174, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.31215077194206303, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -1.0335426482040901, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -1.3839948360419592, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 1.1677373250571075, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.557584157824126, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.2729863759284161, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 1.4473274317431266, enabled: true}
