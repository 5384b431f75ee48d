# checksum fnv1a64 976a9427e0cdd92c
taugait_genome: 1
method: tau-zero
info:
  distance: 0.42329424833966295
  fitness: 3.1838956731370116
  fitness_distance: 3.5368723883204254
  fitness_frequency: 3.1838956731370116
  generation: 18
  phi_0: 2.4000000000000488
  phi_1: 2.4000000000000488
  phi_2: 2.4000000000000488
  phi_3: 2.4000000000000488
  phi_4: 2.3000000000000465
genome:
  id: 1843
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
    - {innovation: 0, source: 0, target: 5, weight: -0.041392892682287186, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.3512532552045944, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.0946195242489432, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.8971009304677513, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.47176413815913837, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.6416545465754118, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.2756106949981005, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 1.0604819352112165, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9517821811171197, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.7419327321054252, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.25163533771253493, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.888731160823347, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: 1.5213663797966166, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 1.4116968322212426, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: -0.5714160771871565, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 1.16980940893081, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.8235341691422747, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.21549697359634878, enabled: true}
