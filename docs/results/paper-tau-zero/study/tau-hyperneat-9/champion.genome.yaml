# checksum fnv1a64 fdd1e5b84ed7b5d6
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.5465803881020808
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 2
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3500000000000272
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 288
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7450285932325629, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.29810246176020216, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.38289805491703466, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.6727929784595734, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.39743810834447935, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.6992993026017628, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.22892646277614234, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.6755941919183182, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.882514416299851, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.44071864556407636, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.10139845274902348, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -1.475931281111238, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.3298627397698392, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.8105354071549479, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.06925076173372435, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.3424792703837971, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.41443566564385725, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.6026628163810188, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.6894951991928151, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.1462340032552656, enabled: true}
