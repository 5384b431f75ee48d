# checksum d846fa7fe200192f
taugait_genome: 1
method: hyperneat
info:
  distance: 0.33842419077183317
  fitness: 1.6898265817498626
  fitness_distance: 2.54677313355659
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 212
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: cosine}
    - {id: 6, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.13857625972567766, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 0.4120045910606649, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.6275337470761704, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.9147668322729541, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 0.6756200069034417, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.17989827336053787, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 0.48712053969829605, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -0.4784793712511717, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.8419415750853592, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -0.32593445952975997, enabled: true}
