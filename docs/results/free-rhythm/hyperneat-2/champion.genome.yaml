# checksum 23aef6ae56570d18
taugait_genome: 1
method: hyperneat
info:
  distance: 0.3013442157807167
  fitness: 1.6898265817498626
  fitness_distance: 2.1753952897079905
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 250
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sine}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.7972647840121163, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.441635105772336, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.8336661024753174, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.4339369571181748, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -1.0833146218558671, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.7282283509242768, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.9359134880622704, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.8006993294895175, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: -0.9558245226593578, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.3716857393043309, enabled: true}
