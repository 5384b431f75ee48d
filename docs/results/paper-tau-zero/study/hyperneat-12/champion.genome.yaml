# checksum fnv1a64 a7a96387f3784c82
taugait_genome: 1
method: hyperneat
info:
  distance: 1.4661973697758957
  fitness: 10
  fitness_distance: 10
  fitness_frequency: 10
  generation: 4
  phi_0: 1.3000000000000262
  phi_1: 1.3000000000000262
  phi_2: 1.2500000000000253
  phi_3: 1.2500000000000253
  phi_4: 1.3000000000000262
genome:
  id: 451
  inputs: 5
  outputs: 2
  nodes:
    - {id: 0, kind: input, activation: sigmoid}
    - {id: 1, kind: input, activation: sigmoid}
    - {id: 2, kind: input, activation: sine}
    - {id: 3, kind: input, activation: sigmoid}
    - {id: 4, kind: input, activation: sigmoid}
    - {id: 5, kind: output, activation: sigmoid}
    - {id: 6, kind: output, activation: cosine}
  connections:
    - {innovation: 0, source: 0, target: 5, weight: 1.3868810512754322, enabled: true}
    - {innovation: 1, source: 1, target: 5, weight: -1.4191321379094775, enabled: true}
    - {innovation: 2, source: 2, target: 5, weight: -0.0341795606272996, enabled: true}
    - {innovation: 3, source: 3, target: 5, weight: 0.6229548747754536, enabled: true}
    - {innovation: 4, source: 4, target: 5, weight: -0.08837850183015905, enabled: true}
    - {innovation: 5, source: 0, target: 6, weight: -0.1332466810724795, enabled: true}
    - {innovation: 6, source: 1, target: 6, weight: 1.4091846772076515, enabled: true}
    - {innovation: 7, source: 2, target: 6, weight: -1.12304175604773, enabled: true}
    - {innovation: 8, source: 3, target: 6, weight: 1.1704576779469438, enabled: true}
    - {innovation: 9, source: 4, target: 6, weight: 0.5460357832006545, enabled: true}
