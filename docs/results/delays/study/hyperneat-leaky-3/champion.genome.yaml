# checksum fnv1a64 52e154ac824f4f13
taugait_genome: 1
method: hyperneat-leaky
info:
  distance: 1.1427025784074436
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 13
  phi_0: 1.7500000000000355
  phi_1: 1.7500000000000355
  phi_2: 1.8000000000000365
  phi_3: 1.7500000000000355
  phi_4: 1.7000000000000344
genome:
  id: 1343
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: gaussian}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.22584129110904705, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.8526286167077693, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.24805940804822146, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.758544837829232, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.4723500741529717, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.34954512914472946, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.28707145231447395, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.635641190579717, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.2656632569041293, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.1724693972994862, enabled: true}
