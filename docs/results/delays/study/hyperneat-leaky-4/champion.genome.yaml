# checksum fnv1a64 821cb1fa081a1628
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.5936238684558937
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 29
  phi_0: 1.8000000000000365
  phi_1: 1.9000000000000385
  phi_2: 1.8500000000000374
  phi_3: 1.9000000000000385
  phi_4: 1.9000000000000385
genome:
  id: 2957
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sine}
    - {id: 1, kind: input, activation: gaussian}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -2.3490099124298656, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.9221762924418319, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.0447550570546034, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -1.6703455032741372, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -2.3738299998986623, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -2.7763338275242297, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.8892802243246674, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.3597636203746208, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -1.5585842353585224, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.7946515677342028, enabled: true}
