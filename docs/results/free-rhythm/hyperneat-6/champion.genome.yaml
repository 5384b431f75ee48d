# checksum 22e8685f692c7561
taugait_genome: 1
method: hyperneat
info:
  distance: 0.30806511385501656
  fitness: 1.6898265817498626
  fitness_distance: 2.239867466034369
  fitness_frequency: 1.6898265817498626
  generation: 2
  phi_0: 0
  phi_1: 0
  phi_2: 0
  phi_3: 0
  phi_4: 0
genome:
  id: 253
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: sine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.4098755327233863, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.2195338464060699, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: 0.9611293692067959, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.47555890535398304, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.03330204653409896, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.3055757792406868, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.2568911667727305, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: 0.013047285105566298, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.9137371987323244, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5832524990610366, enabled: true}
