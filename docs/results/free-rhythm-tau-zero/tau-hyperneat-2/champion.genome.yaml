# checksum cbbabf6fbdd65f4a
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.1023909515465111
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 39
  phi_0: 1.7000000000000344
  phi_1: 1.8000000000000365
  phi_2: 1.8000000000000365
  phi_3: 1.7000000000000344
  phi_4: 1.7000000000000344
genome:
  id: 3907
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: gaussian}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: gaussian}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: identity}
    - {id: 8, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.5480290573293485, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.5695841303702361, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.21988213682366375, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.4808440191598274, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.44240878313706417, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.17996807547724247, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -1.1554671765054398, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.606269793883967, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.6484247687029697, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 2.0723576806843105, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.29916575202021056, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.8343039219946033, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.039479571214519615, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -1.2844594714687156, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.35091253383414944, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 0.32495356564110783, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -0.9072903008339754, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.9703848596867863, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.02040518020199164, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.8310518474579853, enabled: true}
