# checksum c903182e7785c5e2
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.7001896325087307
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 34
  phi_0: 1.2000000000000242
  phi_1: 1.1500000000000232
  phi_2: 1.2500000000000253
  phi_3: 1.4500000000000295
  phi_4: 0.9000000000000182
genome:
  id: 3442
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: cosine}
    - {id: 1, kind: input, activation: sine}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: cosine}
    - {id: 4, kind: input, activation: identity}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: identity}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 0.261450957021763, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -0.23443655380721373, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.2654714953444475, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: -0.7837305354948616, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: 2.0495747865560787, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.2714232914867343, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.3307663634433167, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -2.12946800560074, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.37142852028994655, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 1.9935534519254277, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: 1.0837089342687123, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: -0.023923228763319537, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -1.7113126347288676, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 3.195427231680158, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 0.12711906415993732, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 2.2616838074327035, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: -1.168407673862113, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: -0.5010139290480938, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: 1.8569938554081327, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -2.328737703196781, enabled: true}
