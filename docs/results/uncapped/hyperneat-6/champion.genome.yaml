# checksum 125f5088762ee9fd
taugait_genome: 1
method: hyperneat
info:
  distance: 2.205690806585505
  fitness: 22.05690806585505
  fitness_distance: 22.05690806585505
  fitness_frequency: 10
  generation: 93
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.2000000000000244
genome:
  id: 9383
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: cosine}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: sine}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.10423257637685499, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.0895151245551913, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -2.7074179397893356, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.2599632165708764, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.6140387772612141, enabled: false}
    - {innovation: 5, source: 0, target: 6, weight: 0.8437574303716779, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.10001806484929343, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.03136223732501503, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.9257432160012629, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.3455445144465488, enabled: true}
