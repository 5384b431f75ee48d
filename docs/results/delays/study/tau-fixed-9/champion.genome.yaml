# checksum fnv1a64 60ecce534d4599ba
taugait_genome: 1
method: tau-fixed
info:
  distance: 1.8470459440562117
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 3
  phi_0: 1.7000000000000344
  phi_1: 1.7000000000000344
  phi_2: 1.7000000000000344
  phi_3: 1.7000000000000344
  phi_4: 1.7000000000000344
genome:
  id: 336
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sine}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -1.319229220203659, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.1507436172993165, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.2639509842163998, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.6076395539391037, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.2287871304099927, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.09694081449664682, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.34307562686999654, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.3627299675607538, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.6932943184656458, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.40977306376969214, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 0.7141669134151498, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.21621397181897417, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.04895123682546365, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.022347120527032693, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.5604215031620035, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.9074460977300336, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.17431126310270983, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 0.11044981292398681, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -1.2447877252627195, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: 0.7478146906027457, enabled: true}
