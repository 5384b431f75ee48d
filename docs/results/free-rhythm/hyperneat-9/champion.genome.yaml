# checksum 9a7d1405f5b1cb0d
taugait_genome: 1
method: hyperneat
info:
  distance: 0.4631195963551594
  fitness: 1.6898265817498626
  fitness_distance: 4.062641259267229
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 269
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: identity}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.16318723488773623, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4890203574304018, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.416439808896228, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 1.1739039865829755, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.12928362887349154, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.9131196888976756, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.5921417934155213, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.3579106959573972, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.8274802201051451, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.4087334622034897, enabled: true}
