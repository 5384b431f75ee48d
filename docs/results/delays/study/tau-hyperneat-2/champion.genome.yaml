# checksum fnv1a64 a5f63fb7200675a9
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.020240491076745
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.9000000000000385
  phi_1: 1.9000000000000385
  phi_2: 1.9000000000000385
  phi_3: 1.9000000000000385
  phi_4: 1.9000000000000385
genome:
  id: 458
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: identity}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
    - {id: 7, kind: output, activation: sigmoid}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.3501765543416424, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.9906077675028344, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.6527580293487618, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.1788692312451112, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.31783578083228026, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.5932731543439327, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.05932680480916824, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.28655507525372803, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.7869277891628278, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7487143194380957, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.19528416539249238, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.6990806858415197, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 0.050512498575408626, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: -0.2857976410101126, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.44740583433920317, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.8418545659053607, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.5920284260532701, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.7018868561449665, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 0.0026652226198923823, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.0275506151852285, enabled: true}
