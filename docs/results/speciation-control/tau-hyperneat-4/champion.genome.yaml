# checksum 7786781ea7d16f73
taugait_genome: 1
method: tau-hyperneat
info:
  distance: 1.086000285941744
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 11
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.3000000000000262
  phi_3: 1.3000000000000262
  phi_4: 1.3000000000000262
genome:
  id: 1103
  inputs: 5
  outputs: 4
  nodes:
    - {id: 0, kind: input, activation: identity}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sigmoid}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: identity}
    - {id: 6, kind: output, activation: sine}
    - {id: 7, kind: output, activation: sine}
    - {id: 8, kind: output, activation: sigmoid}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: -0.15643128152724017, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: 1.2637653503797237, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -1.4094758150084958, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.43635047363809565, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.145427276987048, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: 0.6950522115574008, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: -0.8123146165296624, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.0869581026997583, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 0.5573068159637582, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: -1.9028049120765176, enabled: true}
    - {innovation: 10, source: 0, target: 7, weight: -0.6384668100551351, enabled: true}
    - {innovation: 11, source: 1, target: 7, weight: 0.28355718815407216, enabled: true}
    - {innovation: 12, source: 2, target: 7, weight: -0.4296409378139734, enabled: true}
    - {innovation: 13, source: 3, target: 7, weight: 0.8725720889886586, enabled: true}
    - {innovation: 14, source: 4, target: 7, weight: 2.0187060820780585, enabled: true}
    - {innovation: 15, source: 0, target: 8, weight: 1.2359087574697019, enabled: true}
    - {innovation: 16, source: 1, target: 8, weight: 0.3264308875058841, enabled: true}
    - {innovation: 17, source: 2, target: 8, weight: 2.4239527236885943, enabled: true}
    - {innovation: 18, source: 3, target: 8, weight: -0.7272769011289233, enabled: true}
    - {innovation: 19, source: 4, target: 8, weight: -0.9138985150369308, enabled: true}
